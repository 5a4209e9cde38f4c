// The Appendix bounds (src/skateproof/appendix/bounds.hpp): hand-computed values on a small case, soundness
// (the interval results contain the same formulas in double), and input validation.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>

#include "skateproof/appendix/bounds.hpp"
#include "skateproof/model/params.hpp"

namespace {

using namespace skateproof;
using namespace skateproof::bounds;
namespace bn = boost::numeric;

bool contains(const Interval& x, double v) { return bn::lower(x) <= v && v <= bn::upper(x); }

// A small case whose every constant is computed by hand in the comments.
CertifiedConstants small_constants() {
  CertifiedConstants k;
  k.eps_f = 1.0;
  k.f_g_sup = 0.5;
  k.eps_h = 0.001;
  k.inv_Hg_norm = 2.0;
  k.dfg_deta_norm = 1.0;
  k.eta_lo = -1.0;
  k.eta_hi = 1.0;
  return k;
}

BoundsInput small_input(int step1) {
  BoundsInput in;
  in.source = "small.toml";
  in.reference = {1.0, 0.5, 0.5, 0.5};  // M, M3, |η̄|, |η̄̇|
  in.gains.step1 = step1;
  for (int i = 0; i < 3; ++i) {
    in.gains.K_g[i][i] = 2.0;
    in.gains.W_g[i][i] = i == 0 ? 0.25 : 1.0;
  }
  return in;
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = "/tmp/skateproof_bounds_test_" + name + ".toml";
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST_CASE("bounds: hand-computed small case, (22)", "[bounds]") {
  const BoundsResult r = compute(small_constants(), small_input(22));
  // ‖B⁻¹‖ ≤ 2·(1+1) = 4; c1 = 4(‖K‖ + (1+ε_f)M3) = 4(2 + 1) = 12;
  // c0 = 4(1+ε_f)(D|η̄̇| + M + M3 ε_f) = 8(0.5 + 1 + 0.5) = 16; c = 16.
  CHECK(contains(r.B_inv, 4.0));
  CHECK(contains(r.c1, 12.0));
  CHECK(contains(r.c0, 16.0));
  CHECK(contains(r.c, 16.0));
  CHECK(contains(r.lambda_min, 2.0));
  // ε̄_h = λ/(c(1+ε_f)) = 2/32 = 1/16; factor 62.5.
  CHECK(contains(r.eps_h_bar, 0.0625));
  CHECK(contains(r.factor, 62.5));
  CHECK(r.proven);
  // (49): ε_h and ε_h(1+ε_f).
  CHECK(contains(r.limsup_x4, 0.001));
  CHECK(contains(r.limsup_x5, 0.002));
  // After (50), corrected: 2[0.001·2·2.001 + 16·0.001]/(2 − 16·2·0.001) = 0.040004/1.968.
  const double z = 0.040004 / 1.968;
  CHECK(contains(r.limsup_z_g, z));
  CHECK(contains(r.limsup_g, z + 1.0));
  CHECK(contains(r.limsup_g_fg, z + 0.5));
  // Point inputs: the enclosures are a few ulps wide, not wider.
  CHECK(bn::width(r.limsup_z_g) <= 1e-15);
}

TEST_CASE("bounds: (24) scales c by rho_W = sqrt((W^-1)_11 lambda_max(W))", "[bounds]") {
  const BoundsResult r = compute(small_constants(), small_input(24));
  // W = diag(0.25, 1, 1): (W⁻¹)₁₁ = 4, λ_max = 1, ρ = 2; c(24) = 2·16 = 32.
  CHECK(contains(r.rho_W, 2.0));
  CHECK(contains(r.c_24, 32.0));
  CHECK(contains(r.c, 32.0));
  CHECK(contains(r.eps_h_bar, 2.0 / 64.0));
  // Sec. V's W_g = diag(1, 0.01, 0.01) penalises x5* most: ρ = 1.
  BoundsInput in = small_input(24);
  in.gains.W_g = {{{1.0, 0, 0}, {0, 0.01, 0}, {0, 0, 0.01}}};
  CHECK(contains(compute(small_constants(), in).rho_W, 1.0));
}

TEST_CASE("bounds: outside the proven regime no z_g bound is claimed", "[bounds]") {
  CertifiedConstants k = small_constants();
  k.eps_h = 0.0625;  // = ε̄_h: not strictly below
  const BoundsResult r = compute(k, small_input(22));
  CHECK_FALSE(r.proven);
  CHECK(std::isinf(bn::upper(r.limsup_z_g)));
}

TEST_CASE("bounds: soundness, the double formulas lie inside the enclosures", "[bounds]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.01, 3.0);
  for (int n = 0; n < 500; ++n) {
    CertifiedConstants k = small_constants();
    k.eps_f = u(rng);
    k.f_g_sup = k.eps_f / 2;
    k.inv_Hg_norm = 100 * u(rng);
    k.dfg_deta_norm = u(rng);
    BoundsInput in = small_input(22);
    in.reference = {u(rng), 0, 0.5, u(rng)};
    in.reference.u_r3_max = in.reference.u_r_max / 2;
    const double kd = u(rng);
    for (int i = 0; i < 3; ++i) in.gains.K_g[i][i] = kd;
    const BoundsResult r0 = compute(k, in);
    k.eps_h = 0.5 * bn::lower(r0.eps_h_bar);
    const BoundsResult r = compute(k, in);
    const double ef1 = 1 + k.eps_f, M = in.reference.u_r_max, M3 = in.reference.u_r3_max;
    const double B = k.inv_Hg_norm * ef1;
    const double c = std::max(B * (kd + ef1 * M3),
                              B * ef1 * (k.dfg_deta_norm * in.reference.eta_bar_dot_max + M + M3 * k.eps_f));
    const double ebar = kd / (c * ef1);
    const double z = ef1 * (k.eps_h * ef1 * (ef1 + k.eps_h) + c * k.eps_h) / (kd - c * ef1 * k.eps_h);
    REQUIRE(r.proven);
    CHECK(contains(r.c, c));
    CHECK(contains(r.eps_h_bar, ebar));
    CHECK(contains(r.limsup_z_g, z));
    CHECK(contains(r.limsup_g, z + k.eps_f));
  }
}

TEST_CASE("bounds: non-diagonal K_g uses the symmetric part (Gershgorin)", "[bounds]") {
  BoundsInput in = small_input(22);
  in.gains.K_g = {{{2.0, 1.0, 0}, {-1.0, 2.0, 0}, {0, 0, 3.0}}};  // sym part diag(2, 2, 3)
  const BoundsResult r = compute(small_constants(), in);
  CHECK(contains(r.lambda_min, 2.0));
  in.gains.K_g = {{{1.0, 2.0, 0}, {2.0, 1.0, 0}, {0, 0, 1.0}}};  // eigenvalue −1
  CHECK_THROWS_AS(compute(small_constants(), in), InputError);
}

TEST_CASE("bounds: input validation, one line FILE: KEY: problem", "[bounds]") {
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
  CHECK(message("step", "[reference_class]\nu_r_max = 1.0\neta_bar_max = 0.5\neta_bar_dot_max = 0.5\n"
                        "[control]\nstep1 = 23\nK_g = [1.0, 1.0, 1.0]\n") ==
        p + "step.toml: control.step1: expected 22 or 24");
  CHECK(message("missing", "[control]\nstep1 = 22\n") ==
        p + "missing.toml: reference_class: missing key");
  BoundsInput wide = in;
  wide.reference.eta_bar_max = 2.0;
  CHECK_THROWS_AS(compute(small_constants(), wide), InputError);
}
