// Campaign verdicts from enclosures (campaign/validated.hpp, validated/tail.hpp): the rigorous
// e^{−x} against MPFR, the dense output over an interval time, the window bounds on Interval
// against their double form, and one validated run whose every claimed bound is judged (its
// initial state near z_ξ = 0, so that the z_g precondition κ(|ε5| + δ) < 1 is proven).
#include <mpfr.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <sstream>

#include "skateproof/campaign/campaign.hpp"
#include "skateproof/sim/plant.hpp"
#include "skateproof/validated/closed_loop.hpp"
#include "skateproof/validated/tail.hpp"

using namespace skateproof;
using namespace skateproof::campaign;

namespace {

bool contains_exp_neg(const Interval& e, double x) {
  mpfr_t v;
  mpfr_init2(v, 300);
  mpfr_set_d(v, -x, MPFR_RNDN);  // exact
  mpfr_exp(v, v, MPFR_RNDN);     // e^{−x} to 300 bits: far inside any double gap
  const bool in = mpfr_cmp_d(v, e.lower()) >= 0 && mpfr_cmp_d(v, e.upper()) <= 0;
  mpfr_clear(v);
  return in;
}

}  // namespace

TEST_CASE("exp_neg encloses e^-x (MPFR) tightly", "[campaign][validated]") {
  for (double x : {0.0, 1e-300, 1e-12, 0.1, 0.25, 0.2500000001, 1.0, 3.7, 10.0, 50.0, 700.0}) {
    const Interval e = validated::exp_neg(Interval(x));
    INFO("x = " << x);
    CHECK(contains_exp_neg(e, x));
    // A few ulps wide, times 2^m (each of the m squarings doubles the relative width; m ≤ 12
    // here).
    CHECK(e.upper() - e.lower() <= 1e-11 * e.upper());
  }
  // An interval argument: both ends enclosed, decreasing.
  const Interval e = validated::exp_neg(Interval(0.5, 2.0));
  CHECK(contains_exp_neg(e, 0.5));
  CHECK(contains_exp_neg(e, 2.0));
  CHECK(e.upper() < 0.61);  // e^{−0.5} = 0.6065...
  CHECK(e.lower() > 0.13);  // e^{−2} = 0.1353...
  CHECK_THROWS(validated::exp_neg(Interval(-1.0, -0.5)));
}

TEST_CASE("the window bounds on Interval enclose their double form", "[campaign][validated]") {
  WindowBound w;
  w.any = true;
  w.delta = 0.3;
  w.z_g_t1 = 2.5;
  w.lambda_xi = 7.0;
  w.x4 = 0.04;
  w.x5 = 1.8;
  w.c5 = 1.2;
  w.f_g = 2.8;
  w.z_claim = true;
  w.a = 3.0;
  w.B = 0.6;
  const auto pos = [](const Interval& x) {
    return Interval(std::max(0.0, x.lower()), std::max(0.0, x.upper()));
  };
  for (double tau : {0.0, 0.01, 0.5, 3.0}) {
    const auto d = w.at(tau);
    const auto i = w.at_on<Interval>(
        Interval(tau), [](const Interval& x) { return validated::exp_neg(x); }, pos, Interval(0.0));
    for (std::size_t q = 0; q < kQuantities; ++q) {
      INFO("tau = " << tau << ", q = " << q);
      // the double form is within a few ulps of the real bound, so of the enclosure
      CHECK(i[q].lower() <= d[q] * (1 + 1e-15));
      CHECK(i[q].upper() >= d[q] * (1 - 1e-15));
      CHECK(i[q].upper() - i[q].lower() <= 1e-14 * d[q]);
    }
  }
}

namespace {

// The validated cut with fixed initial values, φ, v_x and ψ̇ chosen so that z_ξ(0) = ζ, small:
// x = x* ⋆ ζ ⋆ h(β) (ξ = x*⁻¹ ⋆ x = ζ ⋆ h, z_ξ = ξ ⋆ h⁻¹ = ζ), then x4 → φ = atan(l x4),
// x5 → v_x, x6 → ψ̇ (sim::to_model10 inverted). z_ξ then decays by (34), so δ ≤ |ζ| and
// κ(|ε5| + δ) < 1. Not ζ = 0: |z_ξ| is not smooth there, and the Taylor series of the
// controller's norms fail on an enclosure that contains it.
const Vec3<double> kZeta(2e-3, -1e-3, 1.5e-3);
Campaign near_z_xi_zero() {
  Campaign c =
      load_campaign(std::string(SKATEPROOF_SOURCE_DIR) + "/checks/campaigns/validated-cut.toml");
  c.runs = 1;
  c.t_end = 0.012;  // window [0.008, 0.012]: a few seconds of validated integration
  c.tail = 0.004;
  // Run 0's draw, then fixed, with β = π/2. At other β (0, 1, 1.2, 2, 3, −π/2 tried) today's
  // validated integrator stops within 0.03 s ("invalid number", or no enclosure of the
  // variational equation): there the run would be unresolved, not a test of the verdicts.
  std::array<double, 10> fixed = draw_run(c, 0).initial;
  fixed[9] = 1.5707963267948966;
  for (std::size_t i = 0; i < fixed.size(); ++i) c.initial[i] = Range{fixed[i], fixed[i]};
  const sim::Scenario sc = make_scenario(c, draw_run(c, 0));
  const sim::Regime r = sim::regime_between(sc, sc.t_start, sc.t_start, Saturation::kOff);
  ClState<double> s = sc.initial;
  const Step1Result<double> s1 =
      step1(c.control, r.mode, s, sc.reference.u_r_piece(r.piece, sc.t_start));
  const Vec3<double> h = h_fn(
      transverse::HParams<double>{c.control.transverse.eps5, c.control.transverse.eps6}, fixed[9]);
  const Vec3<double> x = lie::chained_compose(s1.x_star(), lie::chained_compose(kZeta, h));
  const model::PlantParams& p = c.control.plant;
  const double phi = std::atan(p.l * x(0)), v_x = x(1);
  const double psi_dot = -(p.m / p.Jb) * x(2) - (1 + p.J / p.Jb) * x(0) * x(1);
  c.initial[3] = Range{phi, phi};
  c.initial[4] = Range{v_x, v_x};
  c.initial[6] = Range{psi_dot, psi_dot};
  // the construction is right: z_ξ(0) of the run's scenario is ζ
  const sim::Scenario sc2 = make_scenario(c, draw_run(c, 0));
  const Vec3<double> z0 =
      z_xi_of_state(c.control, r.mode, sc2.initial, sc2.reference.u_r_piece(r.piece, 0.0));
  REQUIRE((z0 - kZeta).norm() < 1e-12);
  return c;
}

}  // namespace

TEST_CASE("a validated run from z_xi ~ 0: every claimed bound holds (or x4 is attained)",
          "[campaign][validated][slow]") {
  const Campaign c = near_z_xi_zero();
  const Predicted p = predict(c, 1);
  REQUIRE(p.claimed == std::array<bool, kQuantities>{true, true, true, true});
  const ValidatedRun v = validate_run(c, 0, p);
  INFO(v.stop_reason << " at t = " << v.t_reached << " after " << v.steps << " steps");
  REQUIRE(v.complete);
  CHECK(v.t_reached == c.t_end);
  CHECK(v.delta_hi <= kZeta.norm());  // (34): |z_ξ| decreases; the precondition is proven
  const auto& x4 = v.q[0];
  CHECK((x4.verdict == ValidatedVerdict::kHolds || x4.verdict == ValidatedVerdict::kAttained));
  for (std::size_t q = 1; q < kQuantities; ++q) {
    INFO(kQuantityNames[q] << ": " << v.q[q].reason);
    CHECK(v.q[q].verdict == ValidatedVerdict::kHolds);
  }
  for (const auto& q : v.q) {
    CHECK(q.max_lo <= q.max_hi);
    CHECK(q.excess_lo <= q.excess_hi);
    CHECK(q.max_hi - q.max_lo < 1e-3);  // the tail maxima are enclosed tightly
  }
  // The float run of the same draw lies in the enclosure of each tail maximum, up to its own
  // error (tolerance 1e-8).
  const std::optional<RunRecord> f =
      run_one(c, 0, {}, nullptr, [&](double d, double z) { return window_bound(p, d, z); });
  REQUIRE(f);
  for (std::size_t q = 0; q < kQuantities; ++q) {
    INFO(kQuantityNames[q]);
    CHECK(f->observed[q] >= v.q[q].max_lo - 1e-6);
    CHECK(f->observed[q] <= v.q[q].max_hi + 1e-6);
  }
  // The summary and its exit code: 0.
  const nlohmann::ordered_json s = validated_summary({v}, p);
  std::ostringstream os;
  CHECK(print_validated(s, os) == 0);
  CHECK(s.at("quantities").at("z_g").at("holds").get<long>() == 1);
  // The same run with a budget of 5 steps: unresolved everywhere, naming the horizon.
  ValidatedOptions o;
  o.max_steps = 5;
  const ValidatedRun u = validate_run(c, 0, p, {}, o);
  CHECK_FALSE(u.complete);
  for (const auto& q : u.q) {
    CHECK(q.verdict == ValidatedVerdict::kUnresolved);
    CHECK(q.reason.find("step budget reached") != std::string::npos);
  }
  std::ostringstream os2;
  CHECK(print_validated(validated_summary({u}, p), os2) == 3);
  CHECK(os2.str().find("VALIDATED UNRESOLVED: run 0 seed") != std::string::npos);
}

TEST_CASE("validated_choice: the first N runs, N in [0, runs]", "[campaign][validated]") {
  Campaign c;
  c.runs = 5;
  CHECK(validated_choice(c, 0).empty());
  CHECK(validated_choice(c, 3) == std::vector<long>{0, 1, 2});
  CHECK(validated_choice(c, 5).size() == 5);
  CHECK_THROWS_AS(validated_choice(c, 6), InputError);
  CHECK_THROWS_AS(validated_choice(c, -1), InputError);
}

TEST_CASE("validated_verdict: holds, attained, violated, unresolved", "[campaign][validated]") {
  using V = ValidatedVerdict;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(validated_verdict(false, true, true, true, 1.0, 2.0) == V::kNotClaimed);
  CHECK(validated_verdict(true, true, true, false, -2.0, -1e-9) == V::kHolds);
  CHECK(validated_verdict(true, true, true, false, -2.0, 0.0) == V::kHolds);
  CHECK(validated_verdict(true, true, true, true, -1e-6, 3e-9) == V::kAttained);
  CHECK(validated_verdict(true, true, true, false, -1e-6, 3e-9) == V::kUnresolved);
  CHECK(validated_verdict(true, true, true, false, 1e-12, 3e-9) == V::kViolated);
  CHECK(validated_verdict(true, true, false, false, 1e-12, 3e-9) == V::kViolated);  // stopped later
  CHECK(validated_verdict(true, true, false, true, -2.0, -1.0) == V::kUnresolved);  // stopped
  CHECK(validated_verdict(true, false, true, true, -2.0, -1.0) == V::kUnresolved);  // precondition
  CHECK(validated_verdict(true, true, true, false, nan, nan) == V::kUnresolved);
  CHECK(validated_verdict(true, true, true, true, -1.0, nan) == V::kUnresolved);
}

TEST_CASE("20 proven-regime runs: the float trajectory lies in the validated tube",
          "[campaign][validated][slow]") {
  // The first 20 draws of data/campaigns/proven-regime.toml over their first 2 ms (the
  // validated runs of the whole 30 s are out of reach today: docs/validated.md), the float
  // run at tolerance 1e-13 sampled every 0.1 ms: each sample inside the step's dense output,
  // up to the float run's own error (1e-11 (1 + |x|), as the Sec. V test in tests/validated).
  namespace v = skateproof::validated;
  const Campaign c =
      load_campaign(std::string(SKATEPROOF_SOURCE_DIR) + "/data/campaigns/proven-regime.toml");
  const double t_end = 0.002;
  long samples = 0;
  for (long i = 0; i < 20; ++i) {
    sim::Scenario sc = make_scenario(c, draw_run(c, i));
    sc.abs_tol = sc.rel_tol = 1e-13;
    sc.sample = 1e-4;
    sc.t_end = t_end;
    v::Options o = v::loop_options();
    o.keep_steps = true;
    const v::LoopRun run = v::validate_closed_loop(sc, t_end, o);
    INFO("run " << i << ": " << run.stop_reason);
    REQUIRE(run.complete);
    const sim::SimResult fl = sim::simulate(sc);
    std::size_t k = 0;
    for (const sim::Sample& smp : fl.samples) {
      while (k < run.steps.size() && run.steps[k].t1 < smp.t) ++k;
      REQUIRE(k < run.steps.size());
      const auto at = run.steps[k].at(smp.t);
      for (int j = 0; j < skateproof::kStateDim; ++j) {
        const double x = smp.s(j);
        INFO("t = " << smp.t << ", component " << j << ": " << x << " in " << at[std::size_t(j)]);
        REQUIRE(std::max({0.0, at[std::size_t(j)].lower() - x, x - at[std::size_t(j)].upper()}) <=
                1e-11 * (1 + std::fabs(x)));
      }
      ++samples;
    }
  }
  CHECK(samples >= 20 * 20);
}
