// The constant records of the certificate (docs/certificate.md): kappa24, inv_hg, f_g,
// x4_star, dfg_deta, f12, sigma1, q0, beta1, beta0, and the question they answer. Genuine
// records from the branch and bound of `bounds` are accepted and give the checker's own regime
// and limsups; the checker's transcriptions agree with the certifier's at random points;
// mutated records are all rejected, each with the reason its kind calls for.
#include <catch2/catch.hpp>

#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <functional>
#include <cmath>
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
#include "scaffold.hpp"

namespace {

using namespace skateproof;

const std::string kSrc = SKATEPROOF_SOURCE_DIR;

// What `bounds data/params/proven-regime.toml --reference data/bounds/proven-regime.toml
// --certificate FILE` writes, through the library.
using Genuine = test::Genuine;

const Genuine& genuine() {
  static const Genuine g = test::make_genuine(kSrc + "/data/params/proven-regime.toml",
                                              kSrc + "/data/bounds/proven-regime.toml");
  return g;
}

checker::VerifyReport verify(const std::string& text) {
  return checker::verify_certificate_text(text, checker::VerifyOptions{});
}

std::string text_with(const std::vector<ConstantCertificate>& ks) {
  const Genuine& g = genuine();
  return certificate_text(g.p, g.params_text, g.cases, ks, g.q);
}
std::string text_with(const std::vector<ConstantCertificate>& ks, const AppendixQuestion& q) {
  const Genuine& g = genuine();
  return certificate_text(g.p, g.params_text, g.cases, ks, q);
}

// Replace the n-th occurrence of `from` after position `start`.
std::string replace_after(std::string t, std::size_t start, const std::string& from,
                          const std::string& to) {
  const std::size_t i = t.find(from, start);
  REQUIRE(i != std::string::npos);
  return t.replace(i, from.size(), to);
}

void require_rejected(const std::string& text, const std::string& reason) {
  const checker::VerifyReport rep = verify(text);
  INFO(rep.reason);
  CHECK(rep.exit_code == 1);
  CHECK(rep.reason.find(reason) != std::string::npos);
}

}  // namespace

TEST_CASE("constant records: the genuine records are accepted, quickly", "[checker][slow]") {
  const Genuine& g = genuine();
  REQUIRE(g.ks.size() == 40);
  const auto t0 = std::chrono::steady_clock::now();
  checker::VerifyOptions one;
  one.threads = 1;
  const checker::VerifyReport rep = checker::verify_certificate_text(g.text, one);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  INFO(rep.reason);
  REQUIRE(rep.exit_code == 0);
  CHECK(rep.constants == 40);
  // Each record proves its quantity ≤ upper: the branch and bound's bound raised by the slack
  // 1e-3; the value attained at a verified point lies below.
  using K = checker::ConstantKind;
  test::check_kinds(rep,
                    {{K::kKappa24, &g.r.kappa},
                     {K::kInvHg, &g.r.inv_Hg},
                     {K::kFg, &g.r.f_g},
                     {K::kX4, &g.r.x4_star},
                     {K::kDfDeta, &g.r.dfg_deta},
                     {K::kF12, &g.r.f12},
                     {K::kSigma1, &g.r.sigma1},
                     {K::kQ0, &g.r.q0},
                     {K::kBeta1, &g.r.beta1},
                     {K::kBeta0, &g.r.beta0}},
                    4);
  // The checker's own regime and limsups, from the re-verified numbers: the same verdict as
  // `bounds`, and bounds at least as large (its suprema are the records' uppers, 1e-3 above
  // bounds', and its X5 its own 1-D search), by at most a few times the slack.
  const checker::Limsups& l = rep.limsups;
  CHECK(l.proven == (g.r.regime == bounds::Regime::kProven));
  REQUIRE(l.proven);
  CHECK(l.x4 == g.r.limsup_x4);
  for (const auto& [mine, theirs] : {std::pair{l.x5, g.r.limsup_x5},
                                     {l.z_g, g.r.limsup_z_g},
                                     {l.g, g.r.limsup_g},
                                     {l.kappa_eps5_upper, g.r.kappa_eps5_upper}}) {
    CHECK(mine >= theirs);
    CHECK(mine <= theirs * (1 + 1e-2));
  }
  WARN("verify (det and constant records), one thread: " << secs << " s, " << rep.evaluations
                                                         << " evaluations");
}

TEST_CASE("kappa24: the checker's transcription agrees with the certifier's", "[checker]") {
  const model::Params p = model::load_params(kSrc + "/data/params/proven-regime.toml");
  const auto& t = p.transverse;
  const checker::SymMat3 W{1.0, 0.05, -0.03, 0.02, 0.004, 0.015};
  Mat3<double> Wm;
  Wm << W[0], W[1], W[2], W[1], W[3], W[4], W[2], W[4], W[5];
  const double w11_inv = Wm.inverse()(0, 0);
  std::mt19937_64 gen(20261218);
  double worst = 0;
  for (int mu = 0; mu < 2; ++mu)
    for (int es : {1, -1}) {
      const transverse::FcParams<double> fp{es * t.eps1, t.eps2, es * t.eps3, t.eps4, double(mu)};
      // The sign of N(α) (constant: the set is transverse), floor 0 for the checker.
      const double sign = det_H_g_bar_numerator(fp, 0.3, 0.4) > 0 ? 1 : -1;
      const checker::Kappa k({t.eps1, t.eps2, t.eps3, t.eps4, mu, es, -0.89, 0.89}, W, int(sign),
                             0.0);
      REQUIRE(k.end_reduction_valid());
      for (int i = 0; i < 500; ++i) {
        const double u1 = double(gen() >> 11) * 0x1.0p-53, u2 = double(gen() >> 11) * 0x1.0p-53;
        const int e = int(gen() & 1u);
        const double a1 = 2 * M_PI * u1, a2 = 2 * M_PI * u2, eta = e ? 0.89 : -0.89;
        const appendix::HgPoint<double> h = appendix::hg_point(fp, a1, a2, eta, sign, 0.0);
        const auto br = appendix::kappa24_branches(h.inv, Wm, w11_inv);
        const double mine = std::max(br[0], br[1]);
        const auto theirs = k.at_unit_point(u1, u2, e);
        REQUIRE(theirs[0] <= theirs[1]);
        // Double evaluation of the raw inverse (conditioning ≲ 1e4) against a 64-bit ball.
        worst = std::max(worst, std::fabs(mine - 0.5 * (theirs[0] + theirs[1])) / mine);
      }
    }
  CHECK(worst < 1e-9);
}

TEST_CASE("inv_hg: the checker's transcription agrees with the certifier's", "[checker]") {
  // ‖H̄_g⁻¹‖_F: the checker's closed form in Arb against the inverse of the raw matrix (19)
  // in double (Eigen's LU), at random points of both η̄ signs; the matrices' conditioning
  // (≲ 1e4) bounds the double error, so 1e-9 relative is ample and a wrong entry (an O(1)
  // change of the norm) fails.
  const model::Params p = model::load_params(kSrc + "/data/params/proven-regime.toml");
  const auto& t = p.transverse;
  std::mt19937_64 gen(20261222);
  double worst = 0;
  for (int mu = 0; mu < 2; ++mu)
    for (int es : {1, -1}) {
      const transverse::FcParams<double> fp{es * t.eps1, t.eps2, es * t.eps3, t.eps4, double(mu)};
      const double sign = det_H_g_bar_numerator(fp, 0.3, 0.4) > 0 ? 1 : -1;
      const checker::NormClaim k(checker::NormKind::kInvHg,
                                 {t.eps1, t.eps2, t.eps3, t.eps4, mu, es, -0.89, 0.89}, int(sign),
                                 0.0);
      for (int i = 0; i < 500; ++i) {
        std::array<double, 3> u;
        for (double& x : u) x = double(gen() >> 11) * 0x1.0p-53;
        const double a1 = 2 * M_PI * u[0], a2 = 2 * M_PI * u[1], eta = -0.89 + 1.78 * u[2];
        const Mat3<double> h = H_g_bar(transverse_value(fp, a1, a2, eta));
        const double mine = h.inverse().norm();  // Frobenius
        const auto theirs = k.at_unit_point(u);
        REQUIRE(theirs[0] <= theirs[1]);
        worst = std::max(worst, std::fabs(mine - 0.5 * (theirs[0] + theirs[1])) / mine);
      }
    }
  CHECK(worst < 1e-9);
}

TEST_CASE("f_g, x4_star, dfg_deta: the checker's transcriptions agree with the certifier's",
          "[checker]") {
  // |f_g|, |x4*|, |∂f_g/∂η̄|: the checker's Arb transcription against transverse_value() (35)–(37)
  // in double, at random points of both η̄ signs. The double values are O(1) sums of a few
  // dozen rounded terms, so their error is below 1e-14 (1 + |value|); 1e-12 is ample, and a
  // wrong term (an O(ε) change) fails.
  const model::Params p = model::load_params(kSrc + "/data/params/proven-regime.toml");
  const auto& t = p.transverse;
  std::mt19937_64 gen(20261223);
  using NK = checker::NormKind;
  for (NK kind : {NK::kFg, NK::kX4, NK::kDfDeta}) {
    double worst = 0;
    for (int mu = 0; mu < 2; ++mu)
      for (int es : {1, -1}) {
        const transverse::FcParams<double> fp{es * t.eps1, t.eps2, es * t.eps3, t.eps4, double(mu)};
        const checker::NormClaim k(kind, {t.eps1, t.eps2, t.eps3, t.eps4, mu, es, -0.89, 0.89}, 1,
                                   0.0);
        for (int i = 0; i < 500; ++i) {
          std::array<double, 3> u;
          for (double& x : u) x = double(gen() >> 11) * 0x1.0p-53;
          const double a1 = 2 * M_PI * u[0], a2 = 2 * M_PI * u[1], eta = -0.89 + 1.78 * u[2];
          const transverse::TransverseValue<double> tv = transverse_value(fp, a1, a2, eta);
          const double mine = kind == NK::kFg   ? tv.f_g.norm()
                              : kind == NK::kX4 ? std::fabs(tv.x4_star)
                                                : tv.df_g_deta.norm();
          const auto theirs = k.at_unit_point(u);
          REQUIRE(theirs[0] <= theirs[1]);
          worst = std::max(worst,
                           std::fabs(mine - 0.5 * (theirs[0] + theirs[1])) / (1 + std::fabs(mine)));
        }
      }
    INFO(int(kind));
    CHECK(worst < 1e-12);
  }
}

TEST_CASE("kappa24 records: mutations are rejected with their reason", "[checker][slow]") {
  const Genuine& g = genuine();
  const std::size_t sec = g.text.find("constants 40\n");
  REQUIRE(sec != std::string::npos);
  const auto& t = g.p.transverse;

  SECTION("a box bound below kappa at its centre") {
    auto ks = g.ks;
    CertBox& b = ks[1].boxes[ks[1].boxes.size() / 2];
    const checker::Kappa k({t.eps1, t.eps2, t.eps3, t.eps4, 0, -1, -0.89, 0.89},
                           {1.0, 0.0, 0.0, 0.01, 0.0, 0.01}, g.cases[1].det_sign, g.cases[1].L);
    const double w = std::ldexp(1.0, -b.level[0]), v = std::ldexp(1.0, -b.level[1]);
    const auto at = k.at_unit_point((b.index[0] + 0.5) * w, (b.index[1] + 0.5) * v, 0);
    b.bound = 0.5 * at[0];
    require_rejected(text_with(ks), "constant 1");
    require_rejected(text_with(ks), "is false");
  }
  SECTION("every bound scaled down by 2 %: kappa's upper end is attained") {
    auto ks = g.ks;
    for (auto& k : ks)
      for (auto& b : k.boxes) b.bound *= 0.98;
    require_rejected(text_with(ks), "bound: claimed");
  }
  SECTION("upper is not the largest box bound") {
    std::string txt = g.text;
    const std::size_t i = txt.find(" upper ", sec);
    const std::size_t j = txt.find(" boxes ", i);
    txt.replace(i, j - i, " upper " + checker::hex_double(0.5));
    require_rejected(txt, "upper: claimed");
  }
  // W_g changed in the question and every kappa24 record alike: a claim about another
  // question, re-verified as such.
  auto with_W = [&](std::size_t j, double w) {
    auto ks = g.ks;
    AppendixQuestion q = g.q;
    q.W_g[j] = w;
    for (auto& k : ks)
      if (k.kind == ConstantCertificate::Kind::kKappa24) k.W = q.W_g;
    return text_with(ks, q);
  };
  SECTION("W_g with more weight on z_g2: kappa grows, the claims fail") {
    require_rejected(with_W(3, 1.0), "bound: claimed");
  }
  SECTION("W_g outside W11 (W^-1)11 <= 25") {
    require_rejected(with_W(1, 0.099), "W_g: not proven");  // ρ = 0.99: W11 (W^-1)11 ≈ 50
  }
  SECTION("W_g not positive definite") { require_rejected(with_W(5, -0.01), "W_g: not proven"); }
  SECTION("one record's W_g differs from the question's") {
    auto ks = g.ks;
    ks[2].W[3] = 1.0;
    require_rejected(text_with(ks), "constant 2 (line");
    require_rejected(text_with(ks), "W_g: differs from the question's W_g");
  }
  SECTION("a box left out") {
    auto ks = g.ks;
    ks[3].boxes.erase(ks[3].boxes.begin() + 3);
    require_rejected(text_with(ks), "coverage");
  }
  SECTION("a cell over part of the eta_bar range") {
    // The writer refuses such a cell: edit the text.
    std::string bad = g.text;
    const std::size_t c0 = bad.find("constant 0 ");
    const std::size_t l0 = bad.find('\n', c0) + 1;  // the first box line
    const std::size_t sp1 = bad.find(' ', l0), sp2 = bad.find(' ', sp1 + 1);
    bad.replace(sp2 + 1, 1, "1");  // l3 = 1
    require_rejected(bad, "must span the whole eta_bar range");
  }
  SECTION("a case that does not exist") {
    require_rejected(replace_after(g.text, sec, "kappa24 case 3 ", "kappa24 case 4 "),
                     "is not a case");
  }
  SECTION("the question's eta_bar range beyond the domain, or not symmetric") {
    AppendixQuestion q = g.q;
    q.eta_lo = -1.5, q.eta_hi = 1.5;
    auto ks = g.ks;
    for (auto& k : ks) k.eta_lo = q.eta_lo, k.eta_hi = q.eta_hi;
    require_rejected(text_with(ks, q), "is not a range |eta_bar| <= E inside domain.eta_bar");
    q.eta_lo = 0, q.eta_hi = 0.89;
    for (auto& k : ks) k.eta_lo = q.eta_lo, k.eta_hi = q.eta_hi;
    require_rejected(text_with(ks, q), "is not a range |eta_bar| <= E inside domain.eta_bar");
  }
  SECTION("one record over another eta_bar range than the question's") {
    require_rejected(
        replace_after(g.text, g.text.find("constant 3 "),
                      "eta_bar " + checker::hex_double(-0.89) + " " + checker::hex_double(0.89),
                      "eta_bar " + checker::hex_double(-0.5) + " " + checker::hex_double(0.5)),
        "is not the question's range");
  }
  SECTION("the eta_bar range widened inside the domain: kappa grows, the claims fail") {
    AppendixQuestion q = g.q;
    q.eta_lo = -1.0, q.eta_hi = 1.0;
    auto ks = g.ks;
    for (auto& k : ks) k.eta_lo = -1.0, k.eta_hi = 1.0;
    require_rejected(text_with(ks, q), "bound: claimed");
  }
  SECTION("format: an empty section, numbers out of sequence, a wrong name") {
    std::string none = g.text.substr(0, sec) + "constants 0\nend\n";
    require_rejected(none, "constants: 0 records");
    require_rejected(replace_after(g.text, sec, "constant 1 ", "constant 2 "),
                     "constant number out of sequence");
    require_rejected(replace_after(g.text, sec, " kappa24 ", " kappa25 "), "unknown kind");
    // kappa22 has no W_g: the (24) record's W_g tokens are then too many.
    require_rejected(replace_after(g.text, sec, " kappa24 ", " kappa22 "),
                     "constant: expected 12 fields");
    // A (22) kind in the (24) question: about another controller's coupling.
    require_rejected(replace_after(g.text, sec, " q0 case 0 ", " rho22 case 0 "),
                     "rho22): kind: not a record of controller (24)");
  }
}

TEST_CASE("inv_hg records: mutations are rejected with their reason", "[checker][slow]") {
  const Genuine& g = genuine();
  const auto& t = g.p.transverse;
  const bool inv = g.ks[5].kind == ConstantCertificate::Kind::kInvHg;
  REQUIRE(inv);

  SECTION("a box bound below the norm at its centre") {
    auto ks = g.ks;
    CertBox& b = ks[5].boxes[ks[5].boxes.size() / 3];
    const checker::NormClaim k(
        checker::NormKind::kInvHg,
        {t.eps1, t.eps2, t.eps3, t.eps4, g.cases[1].mu, g.cases[1].eps_sign, -0.89, 0.89},
        g.cases[1].det_sign, g.cases[1].L);
    std::array<double, 3> c;
    for (int d = 0; d < 3; ++d) c[d] = (b.index[d] + 0.5) * std::ldexp(1.0, -b.level[d]);
    b.bound = 0.5 * k.at_unit_point(c)[0];
    require_rejected(text_with(ks), "constant 5 (line");
    require_rejected(text_with(ks), "is false: ||H_g_bar^-1||_F >= ");
  }
  SECTION("every bound just below the value attained at a verified point") {
    // ‖H̄_g⁻¹‖_F ≥ ‖H̄_g⁻¹‖₂ ≥ attained there (its upper bound is 5 % looser: a bound scaled
    // down by 2 % may still hold).
    auto ks = g.ks;
    for (std::size_t i = 4; i < 8; ++i)
      for (auto& b : ks[i].boxes) b.bound = 0.999 * g.r.inv_Hg.attained;
    require_rejected(text_with(ks), "inv_hg): box");
  }
  SECTION("a box left out, or its eta_bar half doubled") {
    auto ks = g.ks;
    ks[6].boxes.erase(ks[6].boxes.begin() + 5);
    require_rejected(text_with(ks), "coverage");
    auto ks2 = g.ks;
    CertBox b = ks2[7].boxes[2];
    b.index[2] ^= 1u;  // the other η̄ half of the same α cell
    if (b.level[2] == 0) b.level[2] = 1;
    ks2[7].boxes.push_back(b);
    require_rejected(text_with(ks2), "coverage");
  }
  SECTION("the eta_bar range widened inside the domain: the norm grows, the claims fail") {
    // κ's records are kept valid for the wider range (their bounds raised), so that the
    // first failure is inv_hg's.
    AppendixQuestion q = g.q;
    q.eta_lo = -1.0, q.eta_hi = 1.0;
    auto ks = g.ks;
    for (auto& k : ks) {
      k.eta_lo = -1.0, k.eta_hi = 1.0;
      if (k.kind == ConstantCertificate::Kind::kKappa24)
        for (auto& b : k.boxes) b.bound *= 4;
    }
    require_rejected(text_with(ks, q), "inv_hg): box");
  }
}

TEST_CASE("3-D records: mutations are rejected with their reason", "[checker][slow]") {
  // f_g, x4_star, dfg_deta, f12, sigma1, q0, beta1, beta0: each mutated (a bound lowered,
  // a box dropped, the wrong case, a record left out) is rejected with its reason.
  const Genuine& g = genuine();
  const auto& t = g.p.transverse;
  using NK = checker::NormKind;
  struct Kind {
    std::size_t first;  // the index of its case 0 record
    NK norm;
    const char *name, *label;
    double attained;
  };
  const Kind kinds[] = {{8, NK::kFg, "f_g", "|f_g|", g.r.f_g.attained},
                        {12, NK::kX4, "x4_star", "|x4*|", g.r.x4_star.attained},
                        {16, NK::kDfDeta, "dfg_deta", "|d f_g/d eta_bar|", g.r.dfg_deta.attained},
                        {20, NK::kF12, "f12", "|f_12|", g.r.f12.attained},
                        {24, NK::kSigma1, "sigma1", "|A_g H_g_bar e1|", g.r.sigma1.attained},
                        {28, NK::kQ0, "q0", "q0", g.r.q0.attained},
                        {32, NK::kBeta1, "beta1", "beta1", g.r.beta1.attained},
                        {36, NK::kBeta0, "beta0", "beta0", g.r.beta0.attained}};
  checker::ClassConsts cc;
  cc.W = g.q.W_g;
  cc.u_r_max = g.q.u_r_max, cc.u_r3_max = g.q.u_r3_max, cc.eta_bar_dot_max = g.q.eta_bar_dot_max;
  cc.K_norm = checker::k_norm_upper(g.q.K_g);
  for (const Kind& kind : kinds) {
    INFO(kind.name);
    for (std::size_t i = kind.first; i < kind.first + 4; ++i) {
      REQUIRE(g.ks[i].case_index == i - kind.first);
      REQUIRE(certificate_text(g.p, g.params_text, g.cases, {g.ks[i]}, g.q)
                  .find(std::string(" ") + kind.name + " case ") != std::string::npos);
    }
    const std::string tag = std::string(kind.name) + "): box";
    {
      // One box's bound halved below the quantity at its centre: refuted there.
      auto ks = g.ks;
      const std::size_t r = kind.first + 1;
      CertBox& b = ks[r].boxes[ks[r].boxes.size() / 3];
      const checker::NormClaim k(
          kind.norm,
          {t.eps1, t.eps2, t.eps3, t.eps4, g.cases[1].mu, g.cases[1].eps_sign, -0.89, 0.89},
          g.cases[1].det_sign, g.cases[1].L, cc);
      std::array<double, 3> c;
      for (int d = 0; d < 3; ++d) c[d] = (b.index[d] + 0.5) * std::ldexp(1.0, -b.level[d]);
      const double at_centre = k.at_unit_point(c)[0];
      REQUIRE(at_centre > 0);
      b.bound = 0.5 * at_centre;
      require_rejected(text_with(ks), "constant " + std::to_string(r) + " (line");
      require_rejected(text_with(ks), std::string("is false: ") + kind.label + " >= ");
    }
    {
      // Every bound of the kind just below the value proven at a point (lowered).
      auto ks = g.ks;
      for (std::size_t i = kind.first; i < kind.first + 4; ++i)
        for (auto& b : ks[i].boxes) b.bound = 0.999 * kind.attained;
      require_rejected(text_with(ks), tag);
    }
    {
      auto ks = g.ks;  // a box dropped
      ks[kind.first + 2].boxes.erase(ks[kind.first + 2].boxes.begin() + 3);
      require_rejected(text_with(ks), "coverage");
    }
    {
      auto ks = g.ks;  // the wrong case: case 2's record relabelled as case 1's
      ks[kind.first + 2].case_index = 1;
      require_rejected(text_with(ks), std::string("a second ") + kind.name + " record for case 1");
    }
    {
      auto ks = g.ks;  // a record left out: the claim no longer covers every case
      ks.erase(ks.begin() + static_cast<std::ptrdiff_t>(kind.first + 3));
      require_rejected(text_with(ks), std::string("case 3 has no ") + kind.name + " record");
    }
  }
}

TEST_CASE("f12, sigma1, q0, beta1, beta0: the checker's transcriptions agree with the certifier's",
          "[checker]") {
  // The checker's Arb transcriptions (its own closed forms: σ1 expanded with cos² + sin² = 1,
  // H̄_g⁻¹ from the cofactors) against appendix/coupling.hpp in double, at random points of
  // both η̄ signs, with a class and a full W_g. The double values are products of a few O(1)
  // to O(10³) factors each rounded to about 1e-15 relative, with H̄_g⁻¹ conditioned ≲ 1e4:
  // 1e-9 relative is ample, and a wrong term fails.
  const model::Params p = model::load_params(kSrc + "/data/params/proven-regime.toml");
  const auto& t = p.transverse;
  const checker::SymMat3 W{1.0, 0.05, -0.03, 0.02, 0.004, 0.015};
  Mat3<double> Wm;
  Wm << W[0], W[1], W[2], W[1], W[3], W[4], W[2], W[4], W[5];
  const double M = 1.6, M3 = 1.05, eta_dot = 0.65, K = 1.7;
  const appendix::ClassConstants kc{Interval(M), Interval(M3), Interval(eta_dot), Interval(K)};
  checker::ClassConsts cc;
  cc.W = W;
  cc.u_r_max = M, cc.u_r3_max = M3, cc.eta_bar_dot_max = eta_dot, cc.K_norm = K;
  std::mt19937_64 gen(20261224);
  using NK = checker::NormKind;
  for (NK kind : {NK::kF12, NK::kSigma1, NK::kQ0, NK::kBeta1, NK::kBeta0}) {
    double worst = 0;
    for (int mu = 0; mu < 2; ++mu)
      for (int es : {1, -1}) {
        const transverse::FcParams<double> fp{es * t.eps1, t.eps2, es * t.eps3, t.eps4, double(mu)};
        const double sign = det_H_g_bar_numerator(fp, 0.3, 0.4) > 0 ? 1 : -1;
        const checker::NormClaim k(kind, {t.eps1, t.eps2, t.eps3, t.eps4, mu, es, -0.89, 0.89},
                                   int(sign), 0.0, cc);
        for (int i = 0; i < 300; ++i) {
          std::array<double, 3> u;
          for (double& x : u) x = double(gen() >> 11) * 0x1.0p-53;
          const double a1 = 2 * M_PI * u[0], a2 = 2 * M_PI * u[1], eta = -0.89 + 1.78 * u[2];
          const appendix::HgPoint<double> h = appendix::hg_point(fp, a1, a2, eta, sign, 0.0);
          double mine = 0;
          switch (kind) {
            case NK::kF12:
              mine = std::hypot(h.tv.f_g(0), h.tv.f_g(1));
              break;
            case NK::kSigma1:
              mine = std::sqrt(appendix::sigma1_sq(h.tv));
              break;
            case NK::kQ0:
              mine = appendix::q0_bound(h.tv, kc);
              break;
            case NK::kBeta1:
              mine = appendix::beta1(h, Wm, kc);
              break;
            default:
              mine = appendix::beta0(h, Wm, kc);
          }
          const auto theirs = k.at_unit_point(u);
          REQUIRE(theirs[0] <= theirs[1]);
          worst = std::max(worst, std::fabs(mine - 0.5 * (theirs[0] + theirs[1])) / mine);
        }
      }
    INFO(int(kind));
    CHECK(worst < 1e-9);
  }
}

TEST_CASE("the records are bound to the question: relabelled, partial, other gains",
          "[checker][slow]") {
  const Genuine& g = genuine();
  checker::VerifyOptions bound;
  bound.params_file = kSrc + "/data/params/proven-regime.toml";
  bound.reference_file = kSrc + "/data/bounds/proven-regime.toml";
  SECTION("the genuine records answer the file's question") {
    const checker::VerifyReport rep = checker::verify_certificate_text(g.text, bound);
    INFO(rep.reason);
    CHECK(rep.exit_code == 0);
    CHECK(rep.reference_bound);
  }
  SECTION("relabelled to eta_bar in [0, 0]: true of another question, rejected for this one") {
    AppendixQuestion q = g.q;
    q.eta_lo = q.eta_hi = 0;
    auto ks = g.ks;
    for (auto& k : ks) k.eta_lo = k.eta_hi = 0;
    const std::string text = text_with(ks, q);
    const checker::VerifyReport alone = verify(text);
    INFO(alone.reason);
    CHECK(alone.exit_code == 0);  // true claims about |eta_bar| <= 0, and said so
    CHECK(alone.question.eta_hi == 0);
    CHECK_FALSE(alone.reference_bound);
    const checker::VerifyReport rep = checker::verify_certificate_text(text, bound);
    CHECK(rep.exit_code == 1);
    CHECK(rep.reason.find("reference_class.eta_bar_max") != std::string::npos);
    CHECK(rep.reason.find("records for another question") != std::string::npos);
  }
  SECTION("another eps_g, u_r_max or K_g in the question") {
    const std::pair<std::function<void(AppendixQuestion&)>, const char*> edits[] = {
        {[](AppendixQuestion& q) { q.eps_g *= 2; }, "control.eps_g"},
        {[](AppendixQuestion& q) { q.u_r_max = 2.0; }, "reference_class.u_r_max"},
        {[](AppendixQuestion& q) { q.K_g[4] = 2.0; }, "control.K_g[1][1]"}};
    for (const auto& [edit, key] : edits) {
      AppendixQuestion q = g.q;
      edit(q);
      const checker::VerifyReport rep = checker::verify_certificate_text(text_with(g.ks, q), bound);
      INFO(key << ": " << rep.reason);
      CHECK(rep.exit_code == 1);
      CHECK(rep.reason.find(key) != std::string::npos);
    }
  }
  SECTION("a certificate without records cannot answer a bounds reference") {
    const std::string none = certificate_text(g.p, g.params_text, g.cases);
    const checker::VerifyReport rep = checker::verify_certificate_text(none, bound);
    CHECK(rep.exit_code == 1);
    CHECK(rep.reason.find("no Appendix records") != std::string::npos);
  }
  SECTION("a hostile certificate meets the total budget: exit 3, nothing decided") {
    checker::VerifyOptions tight = bound;
    tight.max_total_evaluations = 1000;
    const checker::VerifyReport rep = checker::verify_certificate_text(g.text, tight);
    CHECK(rep.exit_code == 3);
    CHECK(rep.reason.find("budget: more than 1000 evaluations") != std::string::npos);
  }
}
