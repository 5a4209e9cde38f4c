#include "skateproof/appendix/bounds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "skateproof/io/decimal.hpp"
#include "skateproof/io/error.hpp"
#include "skateproof/model/params.hpp"

namespace skateproof::bounds {

namespace {

namespace bn = boost::numeric;

double lo(const Interval& x) { return bn::lower(x); }

/// A gain or class the bounds cannot use: the file's KEY, as the reader words its problems.
[[noreturn]] void fail(const std::string& file, const std::string& key, const std::string& what) {
  throw InputError(file + ": " + key + ": " + what);
}

Interval sym(const Mat3& a, std::size_t i, std::size_t j) {
  return (Interval(a[i][j]) + Interval(a[j][i])) / Interval(2.0);
}

}  // namespace

Relaxation BoundsResult::relax(double X4, double X5) const {
  namespace bn = boost::numeric;
  Relaxation r;
  const Interval k(kappa_used), x4(X4), x5v(X5), one(1.0);
  const Interval kx = k * x4;
  r.exists = bn::interval_lib::cerlt(kx, one);
  if (!r.exists) return r;
  const Interval a = Interval(lambda_min.lower()) * (one - kx);
  const Interval f12u(f12.upper);
  const Interval sigma3 = sqrt(one + f12u * f12u);  // sup|A_g e3| = sup sqrt(1 + |f_12|²)
  Interval b1 = x5v * (Interval(sigma1.upper) + x4 * sigma3), b0(0.0);
  if (step1 == 24) {
    const Interval s(sqrt_eps_g_half);
    b1 += x4 * (k * Interval(q0.upper) + s * Interval(beta1.upper));
    b0 = x4 * s * Interval(beta0.upper);
  } else {
    b1 += x4 * Interval(rho22.upper);
  }
  // B is decreasing in a and increasing in b1, b0: evaluate at a's lower and the b's upper ends.
  const Interval al(a.lower()), b1u(b1.upper()), b0u(std::max(0.0, b0.upper()));
  const Interval B = (b1u + sqrt(b1u * b1u + Interval(4.0) * al * b0u)) / (Interval(2.0) * al);
  r.a = a.lower();
  r.b1 = b1.upper();
  r.b0 = b0u.upper();
  r.B = std::max(0.0, B.upper());
  return r;
}

double BoundsResult::x5_zxi_gain() const {
  const Interval X(x4_star.upper);
  return sqrt(Interval(1.0) + eps6 * eps6 + X * X).upper();
}

BoundsResult compute(const model::Params& prm, const certify::CertifyResult& cr,
                     const BoundsInput& in, const Options& o) {
  namespace bn = boost::numeric;
  const std::string& file = in.source;
  const ReferenceClass& rc = in.reference;
  if (-rc.eta_bar_max < prm.domain.eta_lo || rc.eta_bar_max > prm.domain.eta_hi)
    fail(file, "reference_class.eta_bar_max",
         "the class leaves the certified domain of eta_bar [" + std::to_string(prm.domain.eta_lo) +
             ", " + std::to_string(prm.domain.eta_hi) + "]");
  BoundsResult r;
  r.step1 = in.gains.step1;
  r.eta_max = rc.eta_bar_max;
  const Mat3& K = in.gains.K_g;
  // λ_min of the symmetric part of K_g (zᵀK_g z = zᵀ S z): Gershgorin lower bound.
  double lam = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < 3; ++i) {
    Interval g = sym(K, i, i);
    for (std::size_t j = 0; j < 3; ++j)
      if (j != i) g -= bn::abs(sym(K, i, j));
    lam = std::min(lam, lo(g));
  }
  if (!(lam > 0))
    fail(file, "control.K_g",
         "no positive lower bound on lambda_min((K_g + K_g^T)/2) (Gershgorin)");
  r.lambda_min = Interval(lam, lam);
  Interval n1(0.0), ninf(0.0);
  for (std::size_t i = 0; i < 3; ++i) {
    Interval row(0.0), col(0.0);
    for (std::size_t j = 0; j < 3; ++j) {
      row += bn::abs(Interval(K[i][j]));
      col += bn::abs(Interval(K[j][i]));
    }
    ninf = bn::max(ninf, row);
    n1 = bn::max(n1, col);
  }
  r.K_norm = sqrt(n1 * ninf);

  appendix::SupOptions so;
  so.eta_lo = -rc.eta_bar_max;
  so.eta_hi = rc.eta_bar_max;
  so.max_boxes = o.max_boxes;
  so.kappa_tolerance = o.kappa_tolerance;
  so.tolerance = o.tolerance;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) so.W_g(i, j) = in.gains.W_g[std::size_t(i)][std::size_t(j)];
  so.k = appendix::ClassConstants{Interval(rc.u_r_max), Interval(rc.u_r3_max),
                                  Interval(rc.eta_bar_dot_max), Interval(r.K_norm.upper())};
  if (in.gains.step1 == 24) {
    const Mat3& W = in.gains.W_g;
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (W[i][j] != W[j][i]) fail(file, "control.W_g", "must be symmetric");
    const auto w = [&](std::size_t i, std::size_t j) { return Interval(W[i][j]); };
    const Interval m2 = w(0, 0) * w(1, 1) - w(0, 1) * w(1, 0);
    const Interval det = w(0, 0) * (w(1, 1) * w(2, 2) - w(1, 2) * w(2, 1)) -
                         w(0, 1) * (w(1, 0) * w(2, 2) - w(1, 2) * w(2, 0)) +
                         w(0, 2) * (w(1, 0) * w(2, 1) - w(1, 1) * w(2, 0));
    if (!(bn::interval_lib::cergt(w(0, 0), 0.0) && bn::interval_lib::cergt(m2, 0.0) &&
          bn::interval_lib::cergt(det, 0.0)))
      fail(file, "control.W_g", "not proven positive definite (leading minors)");
    r.sqrt_eps_g_half = (sqrt(Interval(in.gains.eps_g)) / Interval(2.0)).upper();
  } else {
    // §7 needs K_g to commute with R̄(θ): K_g = diag(k, k, k3).
    bool ok = K[0][0] == K[1][1];
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j)
        if (i != j && K[i][j] != 0) ok = false;
    if (!ok) fail(file, "control.K_g", "step1 = 22 is bounded for K_g = diag(k, k, k3) only");
    so.K_diag = Vec3<double>(K[0][0], K[1][1], K[2][2]);
  }

  using appendix::Quantity;
  const std::vector<appendix::CaseSpec> cases = appendix::certified_cases(cr);
  auto sup = [&](Quantity q) {
    appendix::Supremum s = appendix::supremum(q, prm, cases, so);
    r.boxes += s.boxes;
    return s;
  };
  const bool s24 = in.gains.step1 == 24;
  so.keep_leaves = o.keep_record_leaves;
  // Every supremum the limsups use keeps its partition for the certificate's records
  // (certificate_records).
  r.kappa = sup(s24 ? Quantity::kKappa24 : Quantity::kKappa22);
  r.inv_Hg = sup(Quantity::kInvHg);
  r.dfg_deta = sup(Quantity::kDfDeta);
  r.x4_star = sup(Quantity::kX4);
  r.f_g = sup(Quantity::kFg);
  r.sigma1 = sup(Quantity::kSigma1);
  r.f12 = sup(Quantity::kF12);
  if (s24) {
    r.q0 = sup(Quantity::kQ0);
    r.beta1 = sup(Quantity::kBeta1);
    r.beta0 = sup(Quantity::kBeta0);
  } else {
    r.rho22 = sup(Quantity::kRho22);
  }
  const auto& tr = prm.transverse;
  r.eps5 = bn::abs(Interval(tr.eps5));
  r.eps6 = bn::abs(Interval(tr.eps6));
  r.eps_h = appendix::eps_h_closed(tr.eps5, tr.eps6);
  r.x5 = appendix::x5_limsup(tr.eps5, tr.eps6, r.x4_star.upper, 20'000);
  r.boxes += r.x5.boxes;

  r.kappa_used = (Interval(r.kappa.upper) * Interval(o.kappa_scale)).upper();
  r.kappa_eps5_upper = (Interval(r.kappa_used) * r.eps5).upper();
  r.kappa_eps5_attained = (Interval(r.kappa.attained) * r.eps5).lower();
  r.eps5_bar_lower = (Interval(1.0) / Interval(r.kappa.upper)).lower();
  const std::string range = " (|eta_bar| <= " + io::upper(r.eta_max) + ")";
  if (r.kappa_eps5_upper < 1) {
    r.regime = Regime::kProven;
    r.reason = "proven: kappa |eps5| <= " + io::upper(r.kappa_eps5_upper, 4) + " < 1" + range;
  } else if (r.kappa_eps5_attained >= 1) {
    r.regime = Regime::kOutside;
    r.reason = "outside: kappa |eps5| >= " + io::lower(r.kappa_eps5_attained, 4) +
               " >= 1 at a verified point" + range +
               ": the small-gain step of the Appendix does not apply";
  } else {
    r.regime = Regime::kUndecided;
    r.reason = "undecided: kappa |eps5| in " +
               io::outward(r.kappa_eps5_attained, r.kappa_eps5_upper, 4) + range;
  }
  r.limsup_x4 = r.eps5.upper();
  r.limsup_x5 = r.x5.upper;
  const double inf = std::numeric_limits<double>::infinity();
  r.limsup_z_g = r.limsup_g = inf;
  if (r.regime == Regime::kProven) {
    const Relaxation rl = r.relax(r.limsup_x4, r.limsup_x5);
    r.limsup_z_g = rl.B;
    r.limsup_g = (Interval(rl.B) + Interval(r.f_g.upper)).upper();
    r.relaxation_rate_lower = rl.a;
  }
  return r;
}

CertifiedBounds certify_then_compute(const model::Params& p, const BoundsInput& in,
                                     certify::CertifyOptions co, const Options& o) {
  CertifiedBounds out;
  out.certified = certify::certify(p, co);
  if (out.certified.verdict == certify::Verdict::kCertified)
    out.bounds = compute(p, out.certified, in, o);
  return out;
}

namespace {

// One record's boxes: the case's partition, every box claiming the case's largest proven box
// bound raised by the relative slack and rounded up. That is still proven on every box, it is
// what the record claims (its `upper`), and the checker then has room on every box but those
// near the supremum, where its own enclosures need to bisect.
std::vector<CertBox> record_boxes(const std::vector<appendix::SupLeaf>& leaves, double slack,
                                  const char* what) {
  double top = 0;
  for (const appendix::SupLeaf& l : leaves) top = std::max(top, l.upper);
  const double b = (Interval(top) * (Interval(1.0) + Interval(slack))).upper();
  if (!std::isfinite(b)) throw std::invalid_argument(std::string(what) + " has an unbounded box");
  std::vector<CertBox> boxes;
  boxes.reserve(leaves.size());
  for (const appendix::SupLeaf& l : leaves) boxes.push_back(CertBox{l.level, l.index, b});
  return boxes;
}

}  // namespace

AppendixRecords certificate_records(const BoundsResult& r, const BoundsInput& in, double slack) {
  const bool s24 = r.step1 == 24;
  if (s24 && r.kappa.leaves.empty())
    throw std::invalid_argument("kappa was not bounded with the eta_bar-end reduction");
  AppendixRecords out;
  AppendixQuestion& q = out.question;
  q.step1 = r.step1;
  q.eta_lo = -r.eta_max;
  q.eta_hi = r.eta_max;
  q.u_r_max = in.reference.u_r_max;
  q.u_r3_max = in.reference.u_r3_max;
  q.eta_bar_dot_max = in.reference.eta_bar_dot_max;
  const Mat3& K = in.gains.K_g;
  const Mat3& W = in.gains.W_g;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) q.K_g[3 * i + j] = K[i][j];
  // (22) uses neither W_g nor eps_g: the question holds W_g = I and eps_g = 0 (the bounds
  // file's reader gives those for (22); docs/certificate.md).
  q.W_g = {W[0][0], W[0][1], W[0][2], W[1][1], W[1][2], W[2][2]};
  q.eps_g = s24 ? in.gains.eps_g : 0.0;
  using Kind = ConstantCertificate::Kind;
  struct Sup {
    Kind kind;
    const appendix::Supremum* sup;
    const char* name;
  };
  // The suprema the limsups use, and D and ||H_g_bar^-1|| that `bounds` prints: (24) §6, (22) §7.
  std::vector<Sup> sups = {{s24 ? Kind::kKappa24 : Kind::kKappa22, &r.kappa, "kappa"},
                           {Kind::kInvHg, &r.inv_Hg, "||H_g_bar^-1||"},
                           {Kind::kFg, &r.f_g, "|f_g|"},
                           {Kind::kX4, &r.x4_star, "|x4*|"},
                           {Kind::kDfDeta, &r.dfg_deta, "|d f_g/d eta_bar|"},
                           {Kind::kF12, &r.f12, "|f_12|"},
                           {Kind::kSigma1, &r.sigma1, "sigma1"}};
  if (s24) {
    sups.push_back({Kind::kQ0, &r.q0, "q0"});
    sups.push_back({Kind::kBeta1, &r.beta1, "beta1"});
    sups.push_back({Kind::kBeta0, &r.beta0, "beta0"});
  } else {
    sups.push_back({Kind::kRho22, &r.rho22, "rho22"});
  }
  for (const Sup& sp : sups) {
    const appendix::Supremum& s = *sp.sup;
    const std::string what = sp.name;
    if (s.leaves.empty())
      throw std::invalid_argument("the partitions of " + what + " were not kept");
    if (!s.converged)
      throw std::invalid_argument("the search for " + what + " stopped at its box budget");
    for (std::size_t i = 0; i < s.leaves.size(); ++i) {
      ConstantCertificate k;
      k.kind = sp.kind;
      k.case_index = i;
      k.eta_lo = q.eta_lo;
      k.eta_hi = q.eta_hi;
      if (k.kind == Kind::kKappa24) k.W = q.W_g;
      k.boxes = record_boxes(s.leaves[i], slack, what.c_str());
      out.records.push_back(std::move(k));
    }
  }
  return out;
}

void write_certificate(const std::string& path, const model::Params& params,
                       const std::string& params_file_text, const certify::CertifyResult& cr,
                       double case_slack, const AppendixRecords* appendix) {
  const std::vector<CaseCertificate> cases = certify::certificate_cases(cr, case_slack);
  if (appendix)
    skateproof::write_certificate(path, params, params_file_text, cases, appendix->records,
                                  appendix->question);
  else
    skateproof::write_certificate(path, params, params_file_text, cases);
}

}  // namespace skateproof::bounds
