// The Appendix records of controller (22) (docs/certificate.md): kappa22 and rho22 with the
// (22) question (K_g = diag(k, k, k3), no W_g or eps_g). The checker's transcriptions agree
// with the certifier's and with κ22's definition, and a κ22 box is confirmed only when all
// four branches are; a genuine (22) certificate from `bounds`
// verifies, bound to its parameter file and bounds reference, and gives the checker's own
// regime and limsups; each new record kind mutated (bound lowered, box dropped, wrong case,
// left out, a record of the other controller) and the (22) question mutated are rejected with
// their reason. Small inputs (tests/checker/data/regime22.toml, bounds22.toml: one case,
// |η̄| ≤ 0.25): the genuine certificate takes about 0.3 s to make and 0.5 s to check.
#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "skateproof/appendix/bounds.hpp"
#include "skateproof/appendix/coupling.hpp"
#include "skateproof/certify/certificate.hpp"
#include "skateproof/certify/certify.hpp"
#include "skateproof/checker/kappa.hpp"
#include "skateproof/checker/reader.hpp"
#include "skateproof/checker/verify.hpp"
#include "skateproof/model/params.hpp"
#include "genuine.hpp"

namespace {

using namespace skateproof;

const std::string kSrc = SKATEPROOF_SOURCE_DIR;
const std::string kParams = kSrc + "/tests/checker/data/regime22.toml";
const std::string kReference = kSrc + "/tests/checker/data/bounds22.toml";

// What `bounds regime22.toml --reference bounds22.toml --certificate FILE` writes.
using Genuine22 = test::Genuine;

const Genuine22& genuine() {
  static const Genuine22 g = test::make_genuine(kParams, kReference);
  return g;
}

// The records in writer order (bounds::certificate_records, one case).
constexpr std::size_t kKappaRecord = 0, kRhoRecord = 7;

std::string text_with(const std::vector<ConstantCertificate>& ks) {
  const Genuine22& g = genuine();
  return certificate_text(g.p, g.params_text, g.cases, ks, g.q);
}
std::string text_with(const AppendixQuestion& q) {
  const Genuine22& g = genuine();
  return certificate_text(g.p, g.params_text, g.cases, g.ks, q);
}

checker::VerifyReport verify(const std::string& text, bool bound = false) {
  checker::VerifyOptions o;
  o.threads = 1;
  if (bound) {
    o.params_file = kParams;
    o.reference_file = kReference;
  }
  return checker::verify_certificate_text(text, o);
}

void require_rejected(const std::string& text, const std::string& reason, bool bound = false) {
  const checker::VerifyReport rep = verify(text, bound);
  INFO(rep.reason);
  CHECK(rep.exit_code == 1);
  CHECK(rep.reason.find(reason) != std::string::npos);
}

checker::ClassConsts class_of(const AppendixQuestion& q) {
  checker::ClassConsts cc;
  cc.W = q.W_g;
  cc.u_r_max = q.u_r_max, cc.u_r3_max = q.u_r3_max, cc.eta_bar_dot_max = q.eta_bar_dot_max;
  cc.K_norm = checker::k_norm_upper(q.K_g);
  cc.K_diag = {q.K_g[0], q.K_g[4], q.K_g[8]};
  return cc;
}

std::array<double, 3> centre_of(const CertBox& b) {
  std::array<double, 3> c;
  for (int d = 0; d < 3; ++d) c[d] = (b.index[d] + 0.5) * std::ldexp(1.0, -b.level[d]);
  return c;
}

}  // namespace

TEST_CASE(
    "kappa22, rho22: the checker's transcriptions agree with the certifier's and with "
    "kappa22's definition",
    "[checker]") {
  // At random points of both η̄ signs and cases, K_g = diag(0.7, 0.7, 3) (k ≠ k3) and
  // M3 = 1.05:
  // - the checker's κ22 (Arb) against appendix::kappa22_branches in double, and against the
  //   definition computed a third way: c = Mᵀ H̄_g⁻ᵀ e1 with M = A_g⁻¹K_g + u Ĵ from Eigen's
  //   inverses of the raw matrices H̄_g (19) and A_g (17), and κ(c, d) the largest |eigenvalue|
  //   of K^{−1/2}(c dᵀ + d cᵀ)K^{−1/2}/2 (d = A_g e3), the sup of |cᵀz dᵀz|/(zᵀKz);
  // - the checker's ρ22 against appendix::rho22.
  // H̄_g⁻¹ is conditioned ≲ 1e4, so the double values carry ≲ 1e-11 relative error; 1e-9 is
  // ample, and a wrong sign, a K unweighted or a missing term (O(1) changes) fail.
  const model::Params p = model::load_params(kSrc + "/data/params/proven-regime.toml");
  const auto& t = p.transverse;
  const double M = 1.6, M3 = 1.05, eta_dot = 0.65, k = 0.7, k3 = 3.0;
  const appendix::ClassConstants kc{Interval(M), Interval(M3), Interval(eta_dot), Interval(3.0)};
  checker::ClassConsts cc;
  cc.u_r_max = M, cc.u_r3_max = M3, cc.eta_bar_dot_max = eta_dot, cc.K_norm = 3.0;
  cc.K_diag = {k, k, k3};
  const Vec3<double> kd(k, k, k3);
  std::mt19937_64 gen(20261224);
  double worst_kappa = 0, worst_def = 0, worst_rho = 0;
  for (int mu = 0; mu < 2; ++mu)
    for (int es : {1, -1}) {
      const transverse::FcParams<double> fp{es * t.eps1, t.eps2, es * t.eps3, t.eps4, double(mu)};
      const double sign = det_H_g_bar_numerator(fp, 0.3, 0.4) > 0 ? 1 : -1;
      const checker::CaseParams cp{t.eps1, t.eps2, t.eps3, t.eps4, mu, es, -0.89, 0.89};
      const checker::Kappa22 kap(cp, int(sign), 0.0, cc);
      const checker::NormClaim rho(checker::NormKind::kRho22, cp, int(sign), 0.0, cc);
      for (int i = 0; i < 200; ++i) {
        std::array<double, 3> u;
        for (double& x : u) x = double(gen() >> 11) * 0x1.0p-53;
        const double a1 = 2 * M_PI * u[0], a2 = 2 * M_PI * u[1], eta = -0.89 + 1.78 * u[2];
        const appendix::HgPoint<double> h = appendix::hg_point(fp, a1, a2, eta, sign, 0.0);
        const auto br = appendix::kappa22_branches(h, kd, M3);
        const double theirs = *std::max_element(br.begin(), br.end());
        const auto mine = kap.at_unit_point(u);
        REQUIRE(mine[0] <= mine[1]);
        const double mid = 0.5 * (mine[0] + mine[1]);
        worst_kappa = std::max(worst_kappa, std::fabs(theirs - mid) / theirs);

        const transverse::TransverseValue<double> tv = transverse_value(fp, a1, a2, eta);
        const Mat3<double> Hinv = H_g_bar(tv).inverse();
        Mat3<double> A = Mat3<double>::Identity();  // (17)
        A(0, 2) = tv.f_g(1);
        A(1, 2) = -tv.f_g(0);
        Mat3<double> Jh = Mat3<double>::Zero();  // p_g's z-part u_r3 (z2, −z1, 0) (14)
        Jh(0, 1) = 1;
        Jh(1, 0) = -1;
        const Mat3<double> K = kd.asDiagonal();
        const Vec3<double> d = A.col(2);
        const Eigen::DiagonalMatrix<double, 3> Kmh(1 / std::sqrt(k), 1 / std::sqrt(k),
                                                   1 / std::sqrt(k3));
        double def = 0;
        for (double ur3 : {M3, -M3}) {
          const Vec3<double> c = (A.inverse() * K + ur3 * Jh).transpose() * Hinv.row(0).transpose();
          const Mat3<double> S = Kmh * (0.5 * (c * d.transpose() + d * c.transpose())) * Kmh;
          const Vec3<double> ev = Eigen::SelfAdjointEigenSolver<Mat3<double>>(S).eigenvalues();
          def = std::max(def, ev.cwiseAbs().maxCoeff());
        }
        worst_def = std::max(worst_def, std::fabs(def - mid) / def);

        const double rho_theirs = appendix::rho22(h, kc);
        const auto rho_mine = rho.at_unit_point(u);
        REQUIRE(rho_mine[0] <= rho_mine[1]);
        worst_rho = std::max(
            worst_rho, std::fabs(rho_theirs - 0.5 * (rho_mine[0] + rho_mine[1])) / rho_theirs);
      }
    }
  CHECK(worst_kappa < 1e-9);
  CHECK(worst_def < 1e-9);
  CHECK(worst_rho < 1e-9);
}

TEST_CASE("(22) certificate: the genuine records verify, bound to their question", "[checker]") {
  const Genuine22& g = genuine();
  REQUIRE(g.ks.size() == 8);
  // (bools: Catch's decomposition of an enum comparison meets boost's Interval operators)
  const bool kappa_first = g.ks[kKappaRecord].kind == ConstantCertificate::Kind::kKappa22;
  const bool rho_last = g.ks[kRhoRecord].kind == ConstantCertificate::Kind::kRho22;
  REQUIRE(kappa_first);
  REQUIRE(rho_last);
  CHECK(g.text.find(" kappa22 case 0 ") != std::string::npos);
  CHECK(g.text.find(" rho22 case 0 ") != std::string::npos);
  CHECK(g.text.find(" kappa24 ") == std::string::npos);
  CHECK(g.text.find(" q0 ") == std::string::npos);
  const checker::VerifyReport rep = verify(g.text, true);
  INFO(rep.reason);
  REQUIRE(rep.exit_code == 0);
  CHECK(rep.reference_bound);
  CHECK(rep.constants == 8);
  CHECK(rep.question.step1 == 22);
  using K = checker::ConstantKind;
  test::check_kinds(rep,
                    {{K::kKappa22, &g.r.kappa},
                     {K::kInvHg, &g.r.inv_Hg},
                     {K::kFg, &g.r.f_g},
                     {K::kX4, &g.r.x4_star},
                     {K::kDfDeta, &g.r.dfg_deta},
                     {K::kF12, &g.r.f12},
                     {K::kSigma1, &g.r.sigma1},
                     {K::kRho22, &g.r.rho22}},
                    1);
  for (K kind : {K::kKappa24, K::kQ0, K::kBeta1, K::kBeta0}) CHECK(rep.of(kind).records == 0);
  // The checker's (22) regime and limsups (b1 = X5(σ1 + X4σ3) + X4ρ22, b0 = 0) from the
  // re-verified numbers: the verdict of `bounds`, bounds at least as large and within 1 %
  // (the records are 1e-3 above bounds' suprema).
  const checker::Limsups& l = rep.limsups;
  REQUIRE(g.r.regime == bounds::Regime::kProven);
  REQUIRE(l.proven);
  CHECK(l.x4 == g.r.limsup_x4);
  CHECK(l.b0 == 0);
  for (const auto& [mine, theirs] : {std::pair{l.x5, g.r.limsup_x5},
                                     {l.z_g, g.r.limsup_z_g},
                                     {l.g, g.r.limsup_g},
                                     {l.kappa_eps5_upper, g.r.kappa_eps5_upper}}) {
    CHECK(mine >= theirs);
    CHECK(mine <= theirs * (1 + 1e-2));
  }
}

TEST_CASE("(22) records: kappa22 and rho22 mutated are rejected with their reason", "[checker]") {
  const Genuine22& g = genuine();
  const auto& t = g.p.transverse;
  const CaseCertificate& c0 = g.cases[0];
  const checker::CaseParams cp{t.eps1, t.eps2,      t.eps3,     t.eps4,
                               c0.mu,  c0.eps_sign, g.q.eta_lo, g.q.eta_hi};
  const checker::ClassConsts cc = class_of(g.q);
  const checker::Kappa22 kap(cp, c0.det_sign, c0.L, cc);
  const checker::NormClaim rho(checker::NormKind::kRho22, cp, c0.det_sign, c0.L, cc);
  struct Kind {
    std::size_t record;
    const char *name, *label;
    double attained;
    const checker::ConstantClaim* claim;
  };
  const Kind kinds[] = {{kKappaRecord, "kappa22", "kappa22", g.r.kappa.attained, &kap},
                        {kRhoRecord, "rho22", "rho22", g.r.rho22.attained, &rho}};
  for (const Kind& kind : kinds) {
    INFO(kind.name);
    const std::string tag = "constant " + std::to_string(kind.record) + " (line";
    {
      // One box's bound halved below the quantity at its centre: refuted there.
      auto ks = g.ks;
      CertBox& b = ks[kind.record].boxes[ks[kind.record].boxes.size() / 3];
      const std::array<double, 3> c = centre_of(b);
      const double at_centre =
          kind.record == kKappaRecord ? kap.at_unit_point(c)[0] : rho.at_unit_point(c)[0];
      REQUIRE(at_centre > 0);
      b.bound = 0.5 * at_centre;
      require_rejected(text_with(ks), tag);
      require_rejected(text_with(ks), std::string("is false: ") + kind.label + " >= ");
    }
    {
      // Every bound just below the value proven at a point: some box cannot hold it.
      auto ks = g.ks;
      for (auto& b : ks[kind.record].boxes) b.bound = 0.999 * kind.attained;
      require_rejected(text_with(ks), std::string(kind.name) + "): box");
    }
    {
      auto ks = g.ks;  // a box dropped
      ks[kind.record].boxes.erase(ks[kind.record].boxes.begin() + 3);
      require_rejected(text_with(ks), "coverage");
    }
    {
      // The wrong case: relabelled to a case the certificate does not have (the writer refuses
      // it: edit the text), and a second record for case 0.
      const std::string from = std::string(" ") + kind.name + " case 0 ";
      std::string bad = g.text;
      bad.replace(bad.find(from), from.size(), std::string(" ") + kind.name + " case 1 ");
      require_rejected(bad, "is not a case of the certificate");
      auto ks = g.ks;
      ks.push_back(ks[kind.record]);
      require_rejected(text_with(ks), std::string("a second ") + kind.name + " record for case 0");
    }
    {
      auto ks = g.ks;  // left out: the claim no longer covers the case
      ks.erase(ks.begin() + static_cast<std::ptrdiff_t>(kind.record));
      require_rejected(text_with(ks), std::string("case 0 has no ") + kind.name + " record");
    }
  }
  {
    // A record of controller (24) in the (22) question (and the (22) records under a (24)
    // question): about another controller's coupling, rejected before any box.
    auto ks = g.ks;
    ks[kRhoRecord].kind = ConstantCertificate::Kind::kQ0;
    require_rejected(text_with(ks), "q0): kind: not a record of controller (22)");
    std::string as24 = g.text;
    const std::string s22 = "question step1 22 ";
    as24.replace(as24.find(s22), s22.size(), "question step1 24 ");
    require_rejected(as24, "kappa22): kind: not a record of controller (24)");
  }
}

TEST_CASE("(22) question: K_g diag(k, k, k3), no W_g or eps_g, bit for bit the reference's",
          "[checker]") {
  const Genuine22& g = genuine();
  {
    AppendixQuestion q = g.q;
    q.K_g[1] = 0.1;
    require_rejected(text_with(q), "K_g: controller (22) is bounded for K_g = diag(k, k, k3) only");
    q = g.q;
    q.K_g[4] = 1.5;
    require_rejected(text_with(q), "differs from K_g[1][1]");
    q = g.q;
    q.K_g[0] = q.K_g[4] = -1;
    require_rejected(text_with(q), "K_g: the diagonal (k, k, k3) must be positive");
    q = g.q;
    q.W_g[1] = 0.01;
    require_rejected(text_with(q), "W_g: controller (22) has none");
    q = g.q;
    q.eps_g = 0.01;
    require_rejected(text_with(q), "eps_g: controller (22) has none");
  }
  {
    // Other gains (a diag K_g still): a claim about another question. Bound to the reference,
    // rejected at once with the key; alone, re-verified as such: with K_g = diag(k, k, k3)
    // whose κ22 exceeds the records' bound at the point where bounds attained its κ22, some
    // box fails.
    const Genuine22& gg = genuine();
    const auto& t = gg.p.transverse;
    const CaseCertificate& c0 = gg.cases[0];
    const checker::CaseParams cp{t.eps1, t.eps2,      t.eps3,      t.eps4,
                                 c0.mu,  c0.eps_sign, gg.q.eta_lo, gg.q.eta_hi};
    const std::array<double, 3> u{gg.r.kappa.at[0] / (2 * M_PI), gg.r.kappa.at[1] / (2 * M_PI),
                                  (gg.r.kappa.at[2] - gg.q.eta_lo) / (gg.q.eta_hi - gg.q.eta_lo)};
    std::optional<AppendixQuestion> other;
    for (const auto& [k, k3] : {std::pair{1.0, 8.0}, {1.0, 0.25}, {4.0, 2.0}, {0.25, 2.0}}) {
      AppendixQuestion q = gg.q;
      q.K_g[0] = q.K_g[4] = k;
      q.K_g[8] = k3;
      const checker::Kappa22 kap(cp, c0.det_sign, c0.L, class_of(q));
      if (kap.at_unit_point(u)[0] > gg.ks[kKappaRecord].boxes.front().bound) {
        other = q;
        break;
      }
    }
    REQUIRE(other.has_value());
    const std::string text = text_with(*other);
    const std::string key =
        other->K_g[8] != gg.q.K_g[8] ? "control.K_g[2][2]" : "control.K_g[0][0]";
    require_rejected(text, key + ": the records are about", true);
    require_rejected(text, "records for another question", true);
    require_rejected(text, "kappa22): box");
  }
  {
    // Another class bound (|u_r3|, which κ22 and ρ22 both use), bound to the reference.
    AppendixQuestion q = g.q;
    q.u_r3_max = 1.2;
    require_rejected(text_with(q), "reference_class.u_r3_max", true);
  }
}

TEST_CASE("kappa22: every branch is confirmed on every box", "[checker]") {
  // For each of the four branches (u_r3 = ±M3, ±cᵀK⁻¹d), a point where it is the largest (found
  // among random points, by appendix::kappa22_branches in double), and a tiny box around it
  // claiming κ22 ≤ 0.999 × that value: the claim is false and must not be confirmed; a checker
  // that bounded fewer branches would confirm it wherever the branch it skips is the largest.
  // The same box with 1.01 × the value is confirmed (the enclosures are tight there).
  const model::Params p = model::load_params(kSrc + "/data/params/proven-regime.toml");
  const auto& t = p.transverse;
  const double M3 = 1.05, k = 0.7, k3 = 3.0;
  checker::ClassConsts cc;
  cc.u_r3_max = M3;
  cc.u_r_max = M3;
  cc.K_diag = {k, k, k3};
  const Vec3<double> kd(k, k, k3);
  const transverse::FcParams<double> fp{t.eps1, t.eps2, t.eps3, t.eps4, 0.0};
  const double sign = det_H_g_bar_numerator(fp, 0.3, 0.4) > 0 ? 1 : -1;
  const checker::Kappa22 kap({t.eps1, t.eps2, t.eps3, t.eps4, 0, 1, -0.89, 0.89}, int(sign), 0.0,
                             cc);
  std::mt19937_64 gen(20261225);
  std::array<bool, 4> seen{};
  for (int i = 0; i < 2000 && !(seen[0] && seen[1] && seen[2] && seen[3]); ++i) {
    // A dyadic box of side 2^-20 (unit coordinates) and its centre.
    std::array<double, 3> u;
    for (double& x : u) x = std::ldexp(double(gen() >> 44), -20);
    checker::UnitBox box;
    for (std::size_t d = 0; d < 3; ++d) box.lo[d] = u[d], box.hi[d] = u[d] + 0x1p-20;
    std::array<double, 3> c;
    for (std::size_t d = 0; d < 3; ++d) c[d] = u[d] + 0x1p-21;
    const appendix::HgPoint<double> h =
        appendix::hg_point(fp, 2 * M_PI * c[0], 2 * M_PI * c[1], -0.89 + 1.78 * c[2], sign, 0.0);
    const auto br = appendix::kappa22_branches(h, kd, M3);
    const std::size_t top = std::size_t(std::max_element(br.begin(), br.end()) - br.begin());
    if (seen[top]) continue;
    seen[top] = true;
    INFO("branch " << top << " at (" << c[0] << ", " << c[1] << ", " << c[2] << ")");
    const checker::Confirmation low = kap.confirm(box, 0.999 * br[top], 40, 4096);
    CHECK_FALSE(low.confirmed);
    const checker::Confirmation high = kap.confirm(box, 1.01 * br[top], 40, 4096);
    CHECK(high.confirmed);
  }
  CHECK(seen[0]);
  CHECK(seen[1]);
  CHECK(seen[2]);
  CHECK(seen[3]);
}
