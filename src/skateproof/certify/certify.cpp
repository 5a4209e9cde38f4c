#include "skateproof/certify/certify.hpp"

#include <atomic>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include "skateproof/bnb/search.hpp"
#include "skateproof/certify/region.hpp"
#include "skateproof/io/decimal.hpp"
#include "skateproof/scalar/scalars.hpp"
#include "skateproof/transverse/case.hpp"
#include "skateproof/transverse/first_subsystem.hpp"
#include "skateproof/transverse/second_subsystem.hpp"
#include "skateproof/transverse/symmetry.hpp"

namespace skateproof::certify {
namespace {

using bnb::Axis;
using bnb::BoxDomain;
using bnb::EngineOptions;
using bnb::EngineResult;
using bnb::kMaxLevel;
using bnb::Leaf;
using bnb::minimize;
using bnb::Stop;

// sign · det H̄_g(α, η̄): hypothesis 1 of Prop. 4.1, (19), through its closed form
// (first_subsystem.hpp; proven in Coq, re-checked on the determinant by the checker).
struct SignedDet {
  transverse::FcParams<double> p;
  double s;
  template <typename T>
  T operator()(const std::array<T, 3>& x) const {
    return lit<T>(s) * det_H_g_bar_closed(transverse::fc_params_as<T>(p), x[0], x[1], x[2]);
  }
};

// sign · det H̄_g(α, η_lo) and sign · det H̄_g(α, η_hi) over α ∈ T²: where both are
// positive, s·N(α) > 0 and their minimum is min over η̄ ∈ [η_lo, η_hi] of s·det H̄_g(α, η̄)
// (det_H_g_bar_closed_ends), so a 2-D search bounds the whole 3-D domain. In the scaled
// form: p, η_lo, η_hi are ε̃, η̃ and the values are κ·det H̄_g (Scaling below).
struct SignedDetEnds {
  transverse::FcParams<double> p;
  double s, eta_lo, eta_hi, nu;
  template <typename T>
  std::array<T, 2> operator()(const std::array<T, 2>& a) const {
    const auto d = det_H_g_bar_closed_ends(transverse::fc_params_as<T>(p), a[0], a[1],
                                           lit<T>(eta_lo), lit<T>(eta_hi), lit<T>(nu));
    return {lit<T>(s) * d[0], lit<T>(s) * d[1]};
  }
};

// λ = 2^a ≈ |ε1| and κ = 2^b ≈ |ε2| of det_H_g_bar_closed_ends' homogeneity: the scaled set
// ε̃ = (ε1/λ, ε2/κ, ε3/λ, ε4/(λκ)) has |ε̃1|, |ε̃2| ∈ [1, 2), ε̃3/ε̃1 = x and ε̃4/(ε̃1ε̃2) = z,
// so a set like ε ~ 1e100, whose N(α) and w² overflow binary64, is searched in range. Used
// only where every scaled value is exact (a power-of-two scaling that stays normal), so the
// scaled search is about the very same set; for ordinary sets it gives bit for bit the
// unscaled results times powers of two.
struct Scaling {
  int a = 0, b = 0;
  transverse::FcParams<double> p;  // ε̃, μ
  double eta_lo = 0, eta_hi = 0, nu = 1;
  double inv_kappa() const { return std::ldexp(1.0, -b); }
};

bool exact_scale(double x, int k, double& out) {
  out = std::ldexp(x, -k);
  return std::isfinite(out) && std::ldexp(out, k) == x && (out == 0 || std::isnormal(out));
}

Scaling scaling_for(const transverse::FcParams<double>& p, double eta_lo, double eta_hi) {
  Scaling sc;
  const int a = p.eps1 != 0 && std::isfinite(p.eps1) ? std::ilogb(p.eps1) : 0;
  const int b = p.eps2 != 0 && std::isfinite(p.eps2) ? std::ilogb(p.eps2) : 0;
  sc.p = p;
  sc.eta_lo = eta_lo;
  sc.eta_hi = eta_hi;
  if (std::abs(a + b) > 500 || std::abs(b) > 1000) return sc;  // ν = 2^(−2(a+b)) normal
  Scaling t = sc;
  t.a = a;
  t.b = b;
  t.nu = std::ldexp(1.0, -2 * (a + b));
  if (exact_scale(p.eps1, a, t.p.eps1) && exact_scale(p.eps2, b, t.p.eps2) &&
      exact_scale(p.eps3, a, t.p.eps3) && exact_scale(p.eps4, a + b, t.p.eps4) &&
      exact_scale(eta_lo, b, t.eta_lo) && exact_scale(eta_hi, b, t.eta_hi))
    return t;
  return sc;
}

// x·2^(−b) rounded down / up (exact unless it leaves the normal range).
double scaled_down(double x, const Scaling& sc) {
  return std::isfinite(x) ? (Interval(x) * Interval(sc.inv_kappa())).lower() : x;
}
double scaled_up(double x, const Scaling& sc) {
  return std::isfinite(x) ? (Interval(x) * Interval(sc.inv_kappa())).upper() : x;
}

// Boxes of the search over β of hypothesis 2's cross-check (certify below): the paper's set
// needs a few hundred; a set whose values underflow binary64 stops here.
constexpr std::uint64_t kHxiBoxes = 4096;

// ± det H_ξ(β) (31).
struct DetHxi {
  transverse::HParams<double> hp;
  double s;
  template <typename T>
  T operator()(const std::array<T, 1>& b) const {
    const transverse::HParams<T> q{lit<T>(hp.eps5), lit<T>(hp.eps6)};
    return lit<T>(s) * transverse::det3(transverse::H_xi(h_fn(q, b[0]), dh_dbeta(q, b[0])));
  }
};
BoxDomain<3> torus_domain(const model::Params& prm) {
  BoxDomain<3> d;
  d.axis[0] = Axis{Interval(0.0), interval_two_pi()};
  d.axis[1] = d.axis[0];
  d.axis[2] = Axis{Interval(prm.domain.eta_lo), Interval(prm.domain.eta_hi)};
  return d;
}

EngineOptions engine_options(const CertifyOptions& o, const model::Params& prm, double tol) {
  EngineOptions e;
  e.tolerance = tol;
  e.max_boxes = o.max_boxes;
  e.max_seconds = o.max_seconds;
  e.form = o.form;
  const bool flat = prm.domain.eta_lo == prm.domain.eta_hi;
  e.init_levels = {3, 3, flat ? 0 : 1};
  return e;
}

// Upper bound of sup G over the domain from minimising −G (tolerance only affects tightness).
template <typename Fn>
double sup_of_neg(const Fn& fn, const BoxDomain<3>& dom, const CertifyOptions& o,
                  const model::Params& prm) {
  EngineOptions e = engine_options(o, prm, 0.01);
  // A box budget only: the constants go into compared outputs (tables), which must not
  // depend on the machine's speed.
  e.max_boxes = std::min<std::uint64_t>(o.max_boxes, 200'000);
  e.max_seconds = std::numeric_limits<double>::infinity();
  const auto r = minimize<3>(fn, dom, e);
  return -r.min_lower;
}

transverse::FcParams<double> case_params(const model::Params& prm, int mu, int eps_sign) {
  const auto& tr = prm.transverse;
  return transverse::Case{mu, eps_sign}.fc_params(tr.eps1, tr.eps2, tr.eps3, tr.eps4);
}

// max |det H̄_g| of a certified case c with parameters p. For μ = 0 and a symmetric η̄ range,
// symmetry M (transverse/symmetry.hpp) maps α1 ∈ [π, 2π] onto [0, π] and leaves |det H̄_g|
// unchanged, so α1 ∈ [0, π] attains it.
void case_max_det(CaseResult& c, const transverse::FcParams<double>& p, const model::Params& prm,
                  const CertifyOptions& o) {
  BoxDomain<3> dom = torus_domain(prm);
  if (o.use_symmetry && p.mu == 0 &&
      transverse::eta_range_symmetric(prm.domain.eta_lo, prm.domain.eta_hi))
    dom.axis[0].hi = interval_pi();
  c.max_abs_upper = sup_of_neg(SignedDet{p, -double(c.sign)}, dom, o, prm);
}

// Hypothesis 1 for case (μ, eps_sign), and max |det H̄_g| when `max_det` is set.
CaseResult run_case(const model::Params& prm, int mu, int eps_sign, const CertifyOptions& o,
                    bool max_det) {
  const auto t0 = std::chrono::steady_clock::now();
  CaseResult c;
  c.mu = mu;
  c.eps_sign = eps_sign;
  const auto& tr = prm.transverse;
  const transverse::FcParams<double> p = case_params(prm, mu, eps_sign);
  const BoxDomain<3> dom = torus_domain(prm);

  // Hypothesis 1 over α ∈ T² only, with η̄ at the ends of its range (SignedDetEnds), on the
  // scaled set (Scaling): its values are κ·det H̄_g.
  const Scaling sc = scaling_for(p, prm.domain.eta_lo, prm.domain.eta_hi);
  const double eta_lo = prm.domain.eta_lo, eta_hi = prm.domain.eta_hi;
  // The sign to prove: that of N(α) at the centre of T² (the sign of det, closed form); if
  // undecided there, try +, and the other sign if det < 0 is then proven at a point.
  const Interval n0 =
      det_H_g_bar_numerator(transverse::fc_params_as<Interval>(sc.p), interval_pi(), interval_pi());
  double s = cerlt(n0, 0.0) ? -1.0 : 1.0;
  BoxDomain<2> dom2;
  dom2.axis = {dom.axis[0], dom.axis[1]};
  EngineOptions e = engine_options(o, prm, o.tolerance);
  e.init_levels = {3, 3};
  e.stop_when_negative = true;
  // κ·det H̄_g at (α, η_lo) and (α, η_hi), rigorous.
  auto at_ends = [&](const std::array<double, 2>& q) {
    return SignedDetEnds{sc.p, 1.0, sc.eta_lo, sc.eta_hi,
                         sc.nu}(std::array<Interval, 2>{Interval(q[0]), Interval(q[1])});
  };
  // Points where det was evaluated rigorously, from every search made.
  std::vector<std::array<double, 2>> pts;
  EngineResult<2> r;
  std::optional<std::array<double, 3>> pos, neg;
  for (int attempt = 0; attempt < 2; ++attempt) {
    r = minimize<2>(SignedDetEnds{sc.p, s, sc.eta_lo, sc.eta_hi, sc.nu}, dom2, e);
    c.boxes += r.boxes;
    pts.push_back(r.u_point);
    pts.push_back(r.max_point);
    if (r.stop != Stop::kNegative) break;
    // Two points where det H̄_g has opposite signs, each re-verified by an interval
    // evaluation at the point: det H̄_g is not invertible somewhere between them.
    for (const auto& q : pts) {
      const auto v = at_ends(q);
      for (int k = 0; k < 2; ++k) {
        const std::array<double, 3> pt{q[0], q[1], k == 0 ? eta_lo : eta_hi};
        if (!pos && cergt(v[k], 0.0)) pos = pt;
        if (!neg && cerlt(v[k], 0.0)) neg = pt;
      }
    }
    if (pos && neg) break;
    s = -s;  // s·det < 0 proven at a point, no point of the other sign yet: try the other sign
  }
  c.stop = r.stop;
  // U: the smallest |det H̄_g| proven at a point, the upper end of |enclosure| (never the
  // signed upper end, which is below |det| where the sign is not the one searched for).
  c.min_abs_upper = std::numeric_limits<double>::infinity();
  for (const auto& q : pts) {
    const auto v = at_ends(q);
    for (int k = 0; k < 2; ++k) {
      const double u = scaled_up(mag(v[k]), sc);
      if (u < c.min_abs_upper)
        c.min_abs_upper = u, c.U_point = {q[0], q[1], k == 0 ? eta_lo : eta_hi};
    }
  }
  const double L = scaled_down(r.min_lower, sc);
  if (pos && neg) {
    c.verdict = Verdict::kViolated;
    c.witness = Witness{*pos, *neg};
    c.min_abs_upper = 0;  // det changes sign, so it vanishes in between: min |det H̄_g| = 0
  } else if (r.stop != Stop::kNegative && r.min_lower > 0 && L > 0) {
    c.verdict = Verdict::kCertified;
    c.sign = int(s);
    c.min_abs_lower = L;
    // Each α cell with the whole η̄ range (level 0): the bound holds on cell × [η_lo, η_hi].
    c.leaves.reserve(r.leaves.size());
    for (const auto& l : r.leaves) {
      Leaf<3> l3;
      l3.cell.level = {l.cell.level[0], l.cell.level[1], 0};
      l3.cell.index = {l.cell.index[0], l.cell.index[1], 0};
      l3.lower = scaled_down(l.lower, sc);
      c.leaves.push_back(l3);
    }
  } else {
    for (const auto& l : r.leaves)
      if (!(l.lower > 0)) ++c.remaining_boxes;
    c.depth_limited = r.depth_limited;
    // Why the search stopped, exactly, and what is known (worded by undecided_reason).
    Undecided& u = c.undecided;
    switch (r.stop) {
      case Stop::kBoxBudget:
        u.cause = UndecidedCause::kBoxBudget;
        u.max_boxes = o.max_boxes;
        break;
      case Stop::kTimeBudget:
        u.cause = UndecidedCause::kTimeBudget;
        u.max_seconds = o.max_seconds;
        break;
      case Stop::kDepthLimit:
        u.cause = UndecidedCause::kDepthLimit;
        break;
      case Stop::kNegative:
        u.cause = UndecidedCause::kNegativeOnly;
        break;
      default:
        u.cause = UndecidedCause::kTolerance;
    }
    u.margin_underflows = r.min_lower > 0 && !(L > 0);
    u.det_underflows = !u.margin_underflows && c.min_abs_upper < DBL_MIN;
    u.det_overflows = !std::isfinite(r.min_lower) && !(r.min_lower > 0);
    u.region = region_verdict(tr.eps1, tr.eps2, tr.eps3, tr.eps4);
  }
  if (max_det && c.verdict == Verdict::kCertified) case_max_det(c, p, prm, o);
  c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return c;
}

}  // namespace

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::kCertified:
      return "certified";
    case Verdict::kViolated:
      return "violated";
    default:
      return "undecided";
  }
}

std::vector<skateproof::CaseCertificate> certificate_cases(const CertifyResult& r, double slack) {
  std::vector<skateproof::CaseCertificate> out;
  const Interval keep = Interval(1.0) - Interval(slack);
  for (const auto& c : r.cases) {
    if (c.verdict != Verdict::kCertified) continue;
    skateproof::CaseCertificate k{c.mu, c.eps_sign, c.sign, 0, c.min_abs_upper, {}};
    k.boxes.reserve(c.leaves.size());
    double L = std::numeric_limits<double>::infinity();
    for (const auto& l : c.leaves) {
      const double b = (Interval(l.lower) * keep).lower();  // l.lower > 0: a weaker bound
      k.boxes.push_back(skateproof::CertBox{l.cell.level, l.cell.index, b});
      L = std::min(L, b);
    }
    k.L = L;
    out.push_back(std::move(k));
  }
  return out;
}

int exit_code(Verdict v) {
  switch (v) {
    case Verdict::kCertified:
      return 0;
    case Verdict::kViolated:
      return 1;
    default:
      return 3;
  }
}

CertifyResult certify(const model::Params& prm, const CertifyOptions& o) {
  if (!rounding_self_test())
    throw std::runtime_error(
        "directed rounding does not work on this machine or build: refusing to certify");
  const auto t0 = std::chrono::steady_clock::now();
  CertifyResult res;
  const std::vector<transverse::Case> specs =
      transverse::cases(prm.transverse.mu, prm.transverse.sign_switch);
  // Symmetry S (transverse/symmetry.hpp): where the η̄ range is symmetric, max |det H̄_g| is
  // the same for (μ, −) as for (μ, +), so the (μ, −) case takes that of (μ, +). It is reported
  // only when every case is certified (res.max_det), so a (μ, −) case whose (μ, +) is not
  // certified needs none.
  const bool mirror = o.use_symmetry && prm.transverse.sign_switch &&
                      transverse::eta_range_symmetric(prm.domain.eta_lo, prm.domain.eta_hi) &&
                      o.max_det;
  res.cases.resize(specs.size());
  std::atomic<std::size_t> done{0};
  {
    std::optional<tbb::global_control> gc;
    if (o.threads > 0) gc.emplace(tbb::global_control::max_allowed_parallelism, o.threads);
    tbb::parallel_for(std::size_t(0), specs.size(), [&](std::size_t i) {
      const bool own = o.max_det && !(mirror && specs[i].eps_sign < 0);
      res.cases[i] = run_case(prm, specs[i].mu, specs[i].eps_sign, o, own);
      if (o.progress) o.progress(++done, specs.size());
    });
    if (mirror)
      for (std::size_t i = 0; i + 1 < specs.size(); i += 2) {  // (μ, +) then (μ, −)
        const CaseResult& plus = res.cases[i];
        CaseResult& minus = res.cases[i + 1];
        if (plus.verdict != Verdict::kCertified || minus.verdict != Verdict::kCertified) continue;
        // N^+(Sα) = N^−(α): proven signs that differ would contradict S.
        if (plus.sign != minus.sign)
          throw std::logic_error(
              "certify: the signs of det H_g_bar of cases (mu, +) and (mu, -) differ, against "
              "symmetry S");
        minus.max_abs_upper = plus.max_abs_upper;
        minus.max_det_by_symmetry = true;
      }
  }

  // Hypothesis 2: det H_ξ(β) ≡ ε5ε6/2 for every β, (31) with h of (39): Lemma
  // det_H_xi_const of src/skateproof/coq/Skateproof.v, kernel-checked for symbolic ε5, ε6
  // (coq_theorems_check). So det H_ξ is enclosed by ε5ε6/2 in interval arithmetic, and its sign
  // is sgn ε5 · sgn ε6, exactly, also where the product underflows binary64 (ε5 = ε6 = 1e-200:
  // det H_ξ = 5e-401 ≠ 0, enclosed in [0, 2^-1074], whose lower end alone proves nothing).
  const transverse::HParams<double> hp{prm.transverse.eps5, prm.transverse.eps6};
  const Interval half = Interval(hp.eps5) * Interval(hp.eps6) / Interval(2.0);
  res.det_Hxi_lower = half.lower();
  res.det_Hxi_upper = half.upper();
  res.det_Hxi_sign = hp.eps5 == 0 || hp.eps6 == 0 ? 0 : (hp.eps5 > 0) == (hp.eps6 > 0) ? 1 : -1;
  // Cross-check of the formula code (transverse::H_xi, h and h' of (28)-(30), (39), which the
  // controller runs) against the identity: its enclosure over T must meet that of ε5ε6/2. A
  // fixed box budget and no time budget: it decides nothing (the identity does), so it may not
  // cost the per-case budgets where the values underflow, and its result is reproducible.
  BoxDomain<1> bd;
  bd.axis[0] = Axis{Interval(0.0), interval_two_pi()};
  EngineOptions e1;
  e1.tolerance = o.tolerance;  // the wanted relative gap, as for det H̄_g
  e1.init_level = 4;
  e1.max_boxes = kHxiBoxes;
  e1.max_seconds = std::numeric_limits<double>::infinity();
  e1.form = o.form;
  const auto lo = minimize<1>(DetHxi{hp, 1.0}, bd, e1);
  const auto hi = minimize<1>(DetHxi{hp, -1.0}, bd, e1);
  res.det_Hxi_search_lower = lo.min_lower;
  res.det_Hxi_search_upper = -hi.min_lower;
  res.det_Hxi_contains_half_eps5_eps6 =
      res.det_Hxi_search_lower <= half.upper() && half.lower() <= res.det_Hxi_search_upper;
  if (!res.det_Hxi_contains_half_eps5_eps6)  // two sound enclosures of one value cannot miss
    throw std::logic_error(
        "certify: the enclosure of det H_xi over beta misses eps5 eps6 / 2, against Lemma "
        "det_H_xi_const: the formula code of H_xi is wrong");
  res.boxes = lo.boxes + hi.boxes;

  bool all_cert = true, any_viol = false;
  for (const auto& c : res.cases) {
    res.boxes += c.boxes;
    all_cert = all_cert && c.verdict == Verdict::kCertified;
    any_viol = any_viol || c.verdict == Verdict::kViolated;
  }
  // Hypothesis 2 holds when ε5ε6 ≠ 0 (the identity above); the parameter file requires it.
  const bool hxi_ok = res.det_Hxi_sign != 0;
  res.verdict = any_viol ? Verdict::kViolated
                         : (all_cert && hxi_ok ? Verdict::kCertified : Verdict::kUndecided);
  res.max_det = o.max_det && res.verdict == Verdict::kCertified;
  res.condition_38 = model::condition_38(prm.transverse.eps1, prm.transverse.eps2,
                                         prm.transverse.eps3, prm.transverse.eps4);
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

std::string undecided_reason(const CaseResult& c, const BudgetNames& names) {
  const Undecided& u = c.undecided;
  std::string why;
  switch (u.cause) {
    case UndecidedCause::kBoxBudget:
      why = "box budget reached (" + std::to_string(u.max_boxes) + " boxes per case, " +
            names.max_boxes + ")";
      break;
    case UndecidedCause::kTimeBudget:
      why = "time budget reached (" + io::nearest(u.max_seconds, 6) + " s per case, " +
            names.max_seconds + ")";
      break;
    case UndecidedCause::kDepthLimit:
      why = std::to_string(c.depth_limited) + " boxes at the depth limit (dyadic level " +
            std::to_string(kMaxLevel) +
            " in every dimension) where the enclosure does not exclude det = 0; every other "
            "box was searched to the end";
      break;
    case UndecidedCause::kNegativeOnly:
      why = "det H_g_bar < 0 is proven at a point, but no point with det > 0 was verified";
      break;
    case UndecidedCause::kTolerance:
      why = "the tolerance was reached with a lower bound L <= 0";
  }
  if (u.margin_underflows)
    why +=
        "; sign*det H_g_bar > 0 is proven on every box (scaled), but the margin L "
        "underflows binary64, so no positive margin can be stated";
  else if (u.det_underflows)
    why += "; |det H_g_bar| <= " + io::upper(c.min_abs_upper) +
           " at a point, below binary64's normal range (2.2e-308): enclosures cannot "
           "separate det from 0 there (underflow)";
  if (u.det_overflows) why += "; the enclosures of det H_g_bar overflow binary64 at these eps";
  if (u.region != RegionVerdict::kUndecided)
    why += std::string("; by ") + kRegionTheorem + " the set is " +
           (u.region == RegionVerdict::kTransverse ? "transverse" : "not transverse");
  return why;
}

}  // namespace skateproof::certify
