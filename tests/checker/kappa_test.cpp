// The constant records of the certificate (docs/certificate.md): kappa24, inv_hg, f_g,
// x4_star, dfg_deta. Genuine records from the branch and bound of `bounds` are accepted; the
// checker's own transcriptions of κ, ‖H̄_g⁻¹‖_F, |f_g|, |x4*| and |∂f_g/∂η̄| agree with the
// certifier's at random points; mutated records are all rejected, each with the reason its
// kind calls for.
#include <catch2/catch.hpp>

#include <Eigen/LU>
#include <algorithm>
#include <chrono>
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
#include "scaffold.hpp"

namespace {

using namespace skateproof;

const std::string kSrc = SKATEPROOF_SOURCE_DIR;

// What `bounds data/params/proven-regime.toml --reference data/bounds/proven-regime.toml
// --certificate FILE` writes, through the library.
struct Genuine {
  model::Params p;
  std::string params_text;
  std::vector<CaseCertificate> cases;
  std::vector<ConstantCertificate> ks;
  bounds::BoundsResult r;
  std::string text;
};

const Genuine& genuine() {
  static const Genuine g = [] {
    Genuine out;
    out.p = model::load_params(kSrc + "/data/params/proven-regime.toml");
    out.params_text = test::slurp(out.p.source);
    const bounds::BoundsInput in =
        bounds::load_bounds_input(kSrc + "/data/bounds/proven-regime.toml");
    certify::CertifyOptions co;
    co.constants = false;
    co.max_seconds = 1e9;
    const certify::CertifyResult cr = certify::certify(out.p, co);
    REQUIRE(cr.verdict == certify::Verdict::kCertified);
    bounds::Options bo;
    bo.keep_record_leaves = true;
    out.r = bounds::compute(out.p, cr, in, bo);
    out.cases = certify::certificate_cases(cr, 1e-9);
    out.ks = bounds::kappa_records(out.r, in, 1e-3);
    for (auto& k : bounds::norm_records(out.r, 1e-3)) out.ks.push_back(std::move(k));
    out.text = certificate_text(out.p, out.params_text, out.cases, out.ks);
    return out;
  }();
  return g;
}

checker::VerifyReport verify(const std::string& text) {
  return checker::verify_certificate_text(text, checker::VerifyOptions{});
}

std::string text_with(const std::vector<ConstantCertificate>& ks) {
  const Genuine& g = genuine();
  return certificate_text(g.p, g.params_text, g.cases, ks);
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
  REQUIRE(g.ks.size() == 20);
  const auto t0 = std::chrono::steady_clock::now();
  checker::VerifyOptions one;
  one.threads = 1;
  const checker::VerifyReport rep = checker::verify_certificate_text(g.text, one);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  INFO(rep.reason);
  REQUIRE(rep.exit_code == 0);
  CHECK(rep.constants == 20);
  // Each record proves its quantity ≤ upper: the branch and bound's bound raised by the slack
  // 1e-3; the value attained at a verified point lies below.
  using K = checker::ConstantKind;
  const std::pair<K, const appendix::Supremum*> kinds[] = {{K::kKappa24, &g.r.kappa},
                                                           {K::kInvHg, &g.r.inv_Hg},
                                                           {K::kFg, &g.r.f_g},
                                                           {K::kX4, &g.r.x4_star},
                                                           {K::kDfDeta, &g.r.dfg_deta}};
  for (const auto& [kind, sup] : kinds) {
    INFO(checker::constant_kind_name(kind));
    CHECK(rep.of(kind).records == 4);
    CHECK(rep.of(kind).upper >= sup->upper);
    CHECK(rep.of(kind).upper <= sup->upper * (1 + 1.1e-3));
    CHECK(rep.of(kind).upper >= sup->attained);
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
  const std::size_t sec = g.text.find("constants 20\n");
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
  SECTION("W_g with more weight on z_g2: kappa grows, the claims fail") {
    auto ks = g.ks;
    for (auto& k : ks) k.W[3] = 1.0;
    require_rejected(text_with(ks), "bound: claimed");
  }
  SECTION("W_g outside W11 (W^-1)11 <= 25") {
    auto ks = g.ks;
    ks[2].W[1] = 0.099;  // ρ = 0.99: W11 (W^-1)11 ≈ 50
    require_rejected(text_with(ks), "W_g: not proven");
  }
  SECTION("W_g not positive definite") {
    auto ks = g.ks;
    ks[0].W[5] = -0.01;
    require_rejected(text_with(ks), "W_g: not proven");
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
  SECTION("the eta_bar range beyond the domain") {
    require_rejected(
        replace_after(g.text, sec,
                      "eta_bar " + checker::hex_double(-0.89) + " " + checker::hex_double(0.89),
                      "eta_bar " + checker::hex_double(-0.89) + " " + checker::hex_double(1.5)),
        "is not a range inside domain.eta_bar");
  }
  SECTION("the eta_bar range widened inside the domain: kappa grows, the claims fail") {
    auto ks = g.ks;
    for (auto& k : ks) k.eta_lo = -1.0, k.eta_hi = 1.0;
    require_rejected(text_with(ks), "bound: claimed");
  }
  SECTION("format: an empty section, numbers out of sequence, a wrong name") {
    std::string none = g.text.substr(0, sec) + "constants 0\nend\n";
    require_rejected(none, "constants: 0 records");
    require_rejected(replace_after(g.text, sec, "constant 1 ", "constant 2 "),
                     "constant number out of sequence");
    require_rejected(replace_after(g.text, sec, " kappa24 ", " kappa22 "), "unknown kind");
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
    auto ks = g.ks;
    for (std::size_t i = 4; i < 8; ++i) ks[i].eta_lo = -1.0, ks[i].eta_hi = 1.0;
    require_rejected(text_with(ks), "inv_hg): box");
  }
}

TEST_CASE("f_g, x4_star, dfg_deta records: mutations are rejected with their reason",
          "[checker][slow]") {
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
                        {16, NK::kDfDeta, "dfg_deta", "|d f_g/d eta_bar|", g.r.dfg_deta.attained}};
  for (const Kind& kind : kinds) {
    INFO(kind.name);
    for (std::size_t i = kind.first; i < kind.first + 4; ++i) {
      REQUIRE(g.ks[i].case_index == i - kind.first);
      REQUIRE(certificate_text(g.p, g.params_text, g.cases, {g.ks[i]})
                  .find(std::string(" ") + kind.name + " case ") != std::string::npos);
    }
    const std::string tag = std::string(kind.name) + "): box";
    {
      // One box's bound halved below the norm at its centre: refuted there.
      auto ks = g.ks;
      const std::size_t r = kind.first + 1;
      CertBox& b = ks[r].boxes[ks[r].boxes.size() / 3];
      const checker::NormClaim k(
          kind.norm,
          {t.eps1, t.eps2, t.eps3, t.eps4, g.cases[1].mu, g.cases[1].eps_sign, -0.89, 0.89},
          g.cases[1].det_sign, g.cases[1].L);
      std::array<double, 3> c;
      for (int d = 0; d < 3; ++d) c[d] = (b.index[d] + 0.5) * std::ldexp(1.0, -b.level[d]);
      const double at_centre = k.at_unit_point(c)[0];
      REQUIRE(at_centre > 0);
      b.bound = 0.5 * at_centre;
      require_rejected(text_with(ks), "constant " + std::to_string(r) + " (line");
      require_rejected(text_with(ks), std::string("is false: ") + kind.label + " >= ");
    }
    {
      // Every bound of the kind just below the value proven at a point.
      auto ks = g.ks;
      for (std::size_t i = kind.first; i < kind.first + 4; ++i)
        for (auto& b : ks[i].boxes) b.bound = 0.999 * kind.attained;
      require_rejected(text_with(ks), tag);
    }
    {
      auto ks = g.ks;
      ks[kind.first + 2].boxes.erase(ks[kind.first + 2].boxes.begin() + 3);
      require_rejected(text_with(ks), "coverage");
    }
  }
}
