// The sharp Appendix bounds (appendix/bounds.hpp, appendix/suprema.hpp): closed forms against
// sampling, every branch-and-bound supremum against a sampled maximum (containment) with its
// attained value below it, the small-gain coefficients by hand, the regime verdicts, and input
// validation.
#include <catch2/catch.hpp>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <string>

#include "skateproof/appendix/bounds.hpp"
#include "skateproof/appendix/suprema.hpp"
#include "skateproof/cli/bounds_json.hpp"
#include "skateproof/model/params.hpp"

namespace {

using namespace skateproof;
using namespace skateproof::bounds;

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = "/tmp/skateproof_bounds_test_" + name + ".toml";
  std::ofstream(path) << text;
  return path;
}

model::Params paper(double eps5, double eps6) {
  model::Params p;
  p.source = "test";
  p.plant = {50.0, 0.3, 0.1, 3.0};
  p.transverse = {0.15, 2.0, 0.8, 0.64, eps5, eps6, {0, 1}, true};
  p.domain = {-1.0, 1.0};
  return p;
}

BoundsInput sec5_class() {
  BoundsInput in;
  in.source = "sec5.toml";
  in.reference = {1.6126, 1.0772, 0.89, 0.655};
  in.gains.step1 = 24;
  for (std::size_t i = 0; i < 3; ++i) {
    in.gains.K_g[i][i] = 1.0;
    in.gains.W_g[i][i] = i == 0 ? 1.0 : 0.01;
  }
  in.gains.eps_g = 0.01;
  return in;
}

}  // namespace

TEST_CASE("eps_h closed form contains the sampled max of |h| and is tight", "[appendix]") {
  for (auto [e5, e6] : {std::pair{0.6, 0.6}, {0.04, 0.6}, {1.0, 0.1}, {2.0, 3.0}, {1e-6, 1e-6}}) {
    double m = 0;
    for (int i = 0; i <= 100000; ++i) {
      const double b = 2 * M_PI * i / 100000;
      const Vec3<double> h = h_fn(transverse::HParams<double>{e5, e6}, b);
      m = std::max(m, h.norm());
    }
    const Interval eh = appendix::eps_h_closed(e5, e6);
    CHECK(eh.upper() >= m);
    CHECK(eh.upper() <= m * (1 + 1e-8));  // the sampling step (1e-4 rad) misses ≤ 1e-8·m
  }
}

TEST_CASE("X5 = sup |(e5 e6/4) sin 2b + X e6 cos b| over beta and |x| <= X", "[appendix]") {
  const double e5 = 0.04, e6 = 0.6, X = 2.9;
  double m = 0;
  for (int i = 0; i <= 200000; ++i) {
    const double b = 2 * M_PI * i / 200000;
    for (double x : {-X, X})
      m = std::max(m, std::fabs(e5 * e6 / 4 * std::sin(2 * b) + x * e6 * std::cos(b)));
  }
  const appendix::Supremum s = appendix::x5_limsup(e5, e6, X, 20000);
  CHECK(s.upper >= m);
  CHECK(s.attained <= s.upper);
  CHECK(s.attained >= m * (1 - 1e-9));  // a value at a point, and the grid's max is below it
  CHECK(s.upper <= s.attained * (1 + 1e-5));
  CHECK(s.upper <= std::fabs(e5 * e6) / 4 + X * std::fabs(e6));  // the closed bound
}

TEST_CASE("(49) as stated holds: |eps5| <= eps_h, X5 <= eps_h (1 + eps_f); not sharp",
          "[appendix]") {
  // The paper's (49): limsup |x4~| <= eps_h and limsup |x5~| <= eps_h (1 + eps_f), with
  // eps_h = max |h| and eps_f >= X = sup |x4*|. The sharp limsups are |eps5| (an identity of
  // step 2) and X5; the paper's follow from them because eps_h >= |h(pi/2)| = |eps5| and
  // X5 <= |eps5 eps6|/4 + X |eps6| <= eps_h (1 + X). The x5~ bound is never sharp here; the x4~
  // one is not where eps6 is large against eps5 (both shipped sets), and is where it is small.
  struct Case {
    double e5, e6, X;
    bool x4_sharp;
  };
  for (const Case c :
       {Case{0.6, 0.6, 3.0233414, false}, Case{0.04, 0.6, 2.9, false}, Case{1.0, 0.1, 0.5, true},
        Case{2.0, 3.0, 1.0, false}, Case{0.6, 1e-3, 3.0, true}, Case{1e-3, 0.6, 3.0, false}}) {
    const Interval eh = appendix::eps_h_closed(c.e5, c.e6);
    const appendix::Supremum x5 = appendix::x5_limsup(c.e5, c.e6, c.X, 20000);
    CHECK(eh.upper() >= std::fabs(c.e5));                 // (49) for x4~ holds
    CHECK(x5.upper <= eh.lower() * (1 + c.X));            // (49) for x5~ holds with eps_f = X
    CHECK(x5.attained < eh.lower() * (1 + c.X) * 0.999);  // and is not sharp
    if (c.x4_sharp)
      CHECK(eh.lower() <= std::fabs(c.e5) * (1 + 1e-12));  // eps_h = |eps5|: sharp
    else
      CHECK(eh.lower() > std::fabs(c.e5) * 1.001);  // eps_h > |eps5|: not sharp
  }
}

TEST_CASE("suprema: kappa and the lower-order constants contain sampled maxima", "[appendix]") {
  const model::Params p = paper(0.04, 0.6);
  certify::CertifyOptions co;
  const certify::CertifyResult cr = certify::certify(p, co);
  REQUIRE(cr.verdict == certify::Verdict::kCertified);
  const auto cases = appendix::certified_cases(cr);
  appendix::SupOptions o;
  o.eta_lo = -0.3;  // a short range keeps the test fast; 0.89 is the campaigns'
  o.eta_hi = 0.3;
  o.W_g = Eigen::Vector3d(1.0, 0.01, 0.01).asDiagonal();
  o.k =
      appendix::ClassConstants{Interval(1.6126), Interval(1.0772), Interval(0.655), Interval(1.0)};
  using appendix::Quantity;
  const appendix::Supremum kappa = appendix::supremum(Quantity::kKappa24, p, cases, o);
  const appendix::Supremum inv = appendix::supremum(Quantity::kInvHg, p, cases, o);
  const appendix::Supremum q0 = appendix::supremum(Quantity::kQ0, p, cases, o);
  double km = 0, im = 0, qm = 0;
  for (const auto& c : cases) {
    const transverse::FcParams<double> fp{c.eps_sign * 0.15, 2.0, c.eps_sign * 0.8, 0.64,
                                          double(c.mu)};
    for (int i = 0; i < 120; ++i)
      for (int j = 0; j < 120; ++j)
        for (double eta : {-0.3, -0.1, 0.1, 0.3}) {
          const auto h = appendix::hg_point(fp, 2 * M_PI * i / 120, 2 * M_PI * j / 120, eta,
                                            double(c.sign), 0.0);
          const auto b = appendix::kappa24_branches(h.inv, skateproof::Mat3<double>(o.W_g), 1.0);
          km = std::max({km, b[0], b[1]});
          Eigen::JacobiSVD<Eigen::Matrix3d> svd(h.inv);
          im = std::max(im, svd.singularValues()(0));
          qm = std::max(qm, appendix::q0_bound(h.tv, o.k));
        }
  }
  CHECK(kappa.upper >= km);
  CHECK(kappa.attained <= kappa.upper);
  CHECK(kappa.upper <= kappa.attained * 1.01);       // within the 0.2 % tolerance, with margin
  CHECK(kappa.attained >= km * 0.99);                // the grid is coarse; the search is not
  CHECK(kappa.upper == Approx(3.12).epsilon(0.01));  // sampled in proofs/appendix-bounds.md §4
  CHECK(inv.upper >= im);
  CHECK(inv.attained <= inv.upper);
  CHECK(inv.upper <= inv.attained * 1.05);
  CHECK(q0.upper >= qm);
  CHECK(kappa.converged);
}

// The η̄-end reduction (proofs/appendix-bounds.md §4) against the search over (α, η̄): the
// two enclosures of each supremum overlap, and the reduced search uses fewer boxes.
TEST_CASE("suprema: the eta_bar-end reduction agrees with the (alpha, eta_bar) search",
          "[appendix]") {
  const model::Params p = paper(0.04, 0.6);
  certify::CertifyOptions co;
  const certify::CertifyResult cr = certify::certify(p, co);
  REQUIRE(cr.verdict == certify::Verdict::kCertified);
  const auto cases = appendix::certified_cases(cr);
  appendix::SupOptions o;
  o.eta_lo = -0.3;
  o.eta_hi = 0.3;
  o.W_g = Eigen::Vector3d(1.0, 0.01, 0.01).asDiagonal();
  using appendix::Quantity;
  for (Quantity q : {Quantity::kKappa24, Quantity::kF12}) {
    REQUIRE(appendix::eta_end_reducible(q, o.W_g));
    appendix::SupOptions full = o;
    full.full_search = true;
    const appendix::Supremum a = appendix::supremum(q, p, cases, o);
    const appendix::Supremum b = appendix::supremum(q, p, cases, full);
    CHECK(a.upper >= b.attained);
    CHECK(b.upper >= a.attained);
    CHECK(a.boxes < b.boxes);
    // The maximiser is at an end of the η̄ range.
    CHECK(std::fabs(a.at[2]) == 0.3);
  }
}

TEST_CASE("relax: the small-gain coefficients of section 8 by hand", "[appendix]") {
  BoundsResult r;
  r.step1 = 24;
  r.kappa_used = 10;
  r.lambda_min = Interval(1.0);
  r.sigma1.upper = 4;
  r.f12.upper = 0.75;  // σ3 = sqrt(1 + 0.5625) = 1.25
  r.q0.upper = 2;
  r.beta1.upper = 100;
  r.beta0.upper = 50;
  r.sqrt_eps_g_half = 0.05;
  const Relaxation x = r.relax(0.05, 1.0);
  REQUIRE(x.exists);
  // a = 1 − 10·0.05 = 0.5; b1 = 1·(4 + 0.05·1.25) + 0.05(10·2 + 0.05·100) = 4.0625 + 1.25;
  // b0 = 0.05·0.05·50 = 0.125; B = (b1 + sqrt(b1² + 4ab0))/(2a).
  CHECK(x.a == Approx(0.5).epsilon(1e-12));
  CHECK(x.a <= 0.5);
  CHECK(x.b1 == Approx(5.3125).epsilon(1e-12));
  CHECK(x.b0 == Approx(0.125).epsilon(1e-12));
  const double B = (5.3125 + std::sqrt(5.3125 * 5.3125 + 4 * 0.5 * 0.125)) / 1.0;
  CHECK(x.B >= B);
  CHECK(x.B == Approx(B).epsilon(1e-12));
  CHECK_FALSE(r.relax(0.1, 1.0).exists);  // κ X4 = 1: no bound
}

TEST_CASE("bounds: regime verdicts, Sec. V outside, eps5 = 0.04 proven", "[appendix]") {
  certify::CertifyOptions co;
  const BoundsInput in = sec5_class();
  for (double e5 : {0.6, 0.04}) {
    const model::Params p = paper(e5, 0.6);
    const certify::CertifyResult cr = certify::certify(p, co);
    REQUIRE(cr.verdict == certify::Verdict::kCertified);
    const BoundsResult r = compute(p, cr, in);
    CHECK(r.kappa.upper <= r.kappa.attained * 1.02);
    CHECK(r.kappa.attained == Approx(10.06).epsilon(0.005));
    CHECK(r.eps5_bar_lower * r.kappa.upper <= 1.0);
    if (e5 == 0.6) {
      CHECK(r.regime == bounds::Regime::kOutside);
      CHECK(r.reason.rfind("outside: kappa |eps5| >= 6.0", 0) == 0);
      CHECK(std::isinf(r.limsup_z_g));
    } else {
      CHECK(r.regime == bounds::Regime::kProven);
      CHECK(r.reason.rfind("proven: kappa |eps5| <= 0.40", 0) == 0);
      CHECK(r.limsup_x4 >= 0.04);
      CHECK(r.limsup_x4 <= 0.04 * (1 + 1e-15));
      CHECK(std::isfinite(r.limsup_z_g));
      CHECK(r.limsup_g >= r.limsup_z_g + r.f_g.upper);
      CHECK(r.relaxation_rate_lower == Approx(1 - 0.04 * r.kappa.upper).epsilon(1e-9));
      const nlohmann::json j = to_json(r, in);
      for (const char* key :
           {"regime", "kappa", "eps5_bar_lower", "limsup", "relaxation_rate_lower"})
        CHECK(j.contains(key));
      CHECK(j["kappa"].contains("upper"));
      CHECK(j["kappa"].contains("attained"));
      for (const char* key : {"x4_tilde", "x5_tilde", "z_g", "g_tilde"})
        CHECK(j["limsup"][key].is_number());
    }
  }
}

TEST_CASE("bounds: input validation, one line FILE: KEY: problem", "[appendix]") {
  const std::string ok =
      "[reference_class]\nu_r_max = 1.0\neta_bar_max = 0.5\neta_bar_dot_max = 0.5\n"
      "[control]\nstep1 = 22\nK_g = [1.0, 1.0, 1.0]\n";
  const BoundsInput in = load_bounds_input(write_temp("ok", ok));
  CHECK(in.reference.u_r3_max >= 1.0);
  CHECK(in.reference.u_r_max > 1.0);  // widened one ulp
  const auto message = [](const std::string& name, const std::string& text) {
    const std::string path = write_temp(name, text);
    try {
      load_bounds_input(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string p = "/tmp/skateproof_bounds_test_";
  CHECK(message("unknown", ok + "foo = 1\n") == p + "unknown.toml: control.foo: unknown key");
  CHECK(message("neg", "[reference_class]\nu_r_max = -1.0\n") ==
        p + "neg.toml: reference_class.u_r_max: must be non-negative");
  CHECK(message("step",
                "[reference_class]\nu_r_max = 1.0\neta_bar_max = 0.5\neta_bar_dot_max = 0.5\n"
                "[control]\nstep1 = 23\nK_g = [1.0, 1.0, 1.0]\n") ==
        p + "step.toml: control.step1: expected 22 or 24");
  CHECK(message("noepsg",
                "[reference_class]\nu_r_max = 1.0\neta_bar_max = 0.5\neta_bar_dot_max = 0.5\n"
                "[control]\nstep1 = 24\nK_g = [1.0, 1.0, 1.0]\nW_g = [1.0, 1.0, 1.0]\n") ==
        p + "noepsg.toml: control.eps_g: missing key");
  CHECK(message("missing", "[control]\nstep1 = 22\n") ==
        p + "missing.toml: reference_class: missing key");
  BoundsInput wide = sec5_class();
  wide.reference.eta_bar_max = 2.0;
  certify::CertifyOptions co;
  const model::Params pp = paper(0.04, 0.6);
  CHECK_THROWS_AS(compute(pp, certify::certify(pp, co), wide), InputError);
  BoundsInput k22 = sec5_class();
  k22.gains.step1 = 22;
  k22.gains.K_g[0][1] = 0.1;
  CHECK_THROWS_AS(compute(pp, certify::certify(pp, co), k22), InputError);
}

TEST_CASE(
    "(50): the step after it needs (eps_h_bar - eps_h)/2, the paper's (eps_h + eps_h_bar)/2 fails",
    "[appendix]") {
  // The paper, after (50): with ε̄_h = 2λ/(c(1 + ε_f)) and |x̃4| < (ε_h + ε̄_h)/2 it writes
  //   2λ − c(1 + ε_f)|x̃4| > c(1 + ε_f)(ε_h + ε̄_h)/2.
  // The left side is > 2λ − c(1 + ε_f)(ε_h + ε̄_h)/2 = c(1 + ε_f)(ε̄_h − ε_h)/2, which is the
  // right side with the second term corrected. Over seeded random (λ, c, ε_f, ε_h < ε̄_h) and
  // |x̃4| = θ(ε_h + ε̄_h)/2, θ ∈ [0, 0.999]: the corrected inequality is proven in interval
  // arithmetic at every draw, and the printed one is refuted (certainly false) at every draw
  // with θ ≥ 0.51 and ε_h ≥ 0.34 ε̄_h: it fails iff 2ε̄_h ≤ (1 + θ)(ε_h + ε̄_h), and there
  // (1 + θ)(ε_h + ε̄_h) ≥ 1.51 · 1.34 ε̄_h > 2.02 ε̄_h.
  namespace bl = boost::numeric::interval_lib;
  std::mt19937 rng(50);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int refuted = 0;
  for (int i = 0; i < 2000; ++i) {
    const Interval lam(0.1 + 5 * u(rng)), c(0.1 + 5 * u(rng)), ef(3 * u(rng));
    const Interval cf = c * (Interval(1.0) + ef);
    const Interval eh_bar = Interval(2.0) * lam / cf;
    const double frac = 0.999 * u(rng);
    const Interval eh = eh_bar * Interval(frac);  // ε_h < ε̄_h
    const double theta = 0.999 * u(rng);
    const Interval x4 = Interval(theta) * (eh + eh_bar) / Interval(2.0);
    const Interval lhs = Interval(2.0) * lam - cf * x4;
    INFO("draw " << i);
    CHECK(bl::cergt(lhs, cf * (eh_bar - eh) / Interval(2.0)));  // the corrected step
    const bool printed_false = bl::cerle(lhs, cf * (eh + eh_bar) / Interval(2.0));
    if (theta >= 0.51 && frac >= 0.34) CHECK(printed_false);
    refuted += printed_false;
  }
  CHECK(refuted >= 600);  // at least the draws with θ ≥ 0.51 and ε_h ≥ 0.34 ε̄_h (about 32 %)
}
