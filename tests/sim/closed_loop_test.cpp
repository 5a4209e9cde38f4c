// Closed-loop properties along integrated runs of the Sec. V scenarios.
#include <catch2/catch.hpp>
#include <boost/numeric/odeint.hpp>
#include <cmath>

#include "skateproof/sim/closed_loop.hpp"
#include "skateproof/sim/scenario.hpp"

namespace {

using namespace skateproof;

sim::Scenario nominal(sim::PlantKind kind) {
  sim::Scenario sc =
      sim::load_scenario(SKATEPROOF_SOURCE_DIR "/data/scenarios/paper-section5-nominal.toml");
  sc.plant = kind;
  return sc;
}

double max_diff(const sim::SimResult& a, const sim::SimResult& b) {
  double d = 0;
  const std::size_t n = std::min(a.samples.size(), b.samples.size());
  for (std::size_t i = 0; i < n; ++i)
    d = std::max(d, (a.samples[i].s - b.samples[i].s).cwiseAbs().maxCoeff());
  return d;
}

}  // namespace

TEST_CASE("physical plant (k = 0) mapped by (8)-(9) follows (10) in closed loop", "[sim]") {
  // Same closed loop, integrated in two coordinate systems over [0, 7] (across the velocity
  // jump at t = 5). A modelling mismatch would give an O(1) difference that does not shrink
  // with the tolerance; integration error shrinks with it (at least linearly for dopri5 with
  // tolerance-proportional error control). The max is over all 16 states, β included, which
  // the bursts make sensitive. Measured: 1.4e-3 at 1e-8, 6.4e-6 at 1e-10.
  sim::SimOptions o;
  o.t_end = 7.0;
  sim::Scenario phys = nominal(sim::PlantKind::kPhysical), nom = nominal(sim::PlantKind::kNominal);
  phys.sample = nom.sample = 0.05;
  o.tol_scale = 10.0;  // 1e-8
  const double d_loose = max_diff(sim::simulate(phys, o), simulate(nom, o));
  o.tol_scale = 0.1;  // 1e-10
  const double d_tight = max_diff(simulate(phys, o), simulate(nom, o));
  INFO("difference at 1e-8: " << d_loose << ", at 1e-10: " << d_tight);
  REQUIRE(d_tight < 1e-4);
  REQUIRE(d_tight < d_loose / 10);
}

TEST_CASE("(34) along a nominal run: |z_xi| decays exactly at the rate of K_xi", "[sim]") {
  // K_ξ = 5 I: |z_ξ(t)| = e^{−5t}|z_ξ(0)| on [0, 2] (inside the first chart piece, no
  // switching). Relative error budget: integration at 1e-11 amplified by the closed loop;
  // 1e-6 relative leaves two orders of margin over the measured ~1e-8.
  sim::Scenario sc = nominal(sim::PlantKind::kNominal);
  sc.sample = 0.1;
  sim::SimOptions o;
  o.t_end = 2.0;
  o.tol_scale = 0.01;
  const sim::SimResult r = simulate(sc, o);
  const double z0 = r.samples.front().z_xi.norm();
  REQUIRE(z0 > 0.1);
  for (const sim::Sample& s : r.samples) {
    const double expected = z0 * std::exp(-5.0 * (s.t - r.samples.front().t));
    INFO("t = " << s.t);
    REQUIRE(std::fabs(s.z_xi.norm() - expected) <= 1e-6 * expected + 1e-12);
  }
}

TEST_CASE("autodiff x*-dot agrees with a 5-point finite difference along a trajectory",
          "[sim][slow]") {
  // A check only: ẋ* in the controller is autodiff. The trajectory around t0 is integrated
  // with fixed-step RK4 (δ = 1e-5 s, local error ~δ⁵: rounding-level), x* sampled at t0 ± h,
  // ± 2h with h = 1e-3 s. The 5-point difference has truncation h⁴ f⁽⁵⁾/30 and rounding
  // ~1e-16/h; with time scales ≳ 0.05 s this is ≲ 1e-7 relative, so 1e-5 relative (floor 1e-5)
  // is honest yet fails for any missing term (O(1) differences).
  namespace ode = boost::numeric::odeint;
  const sim::Scenario sc = nominal(sim::PlantKind::kPhysical);
  sim::SimOptions o;
  o.record = false;
  o.tol_scale = 0.1;
  for (double t0 : {3.3, 7.3, 11.7, 20.2}) {
    o.t_end = t0;
    const sim::SimResult r = simulate(sc, o);
    const sim::Regime reg = regime_between(sc, t0 - 0.01, t0 + 0.01, Saturation::kOff);
    auto rhs = [&](const sim::SimVector& y, sim::SimVector& dy, double t) {
      closed_loop_rhs(sc, reg, y, dy, t);
    };
    const double h = 1e-3, delta = 1e-5;
    Vec3<double> f[5];
    for (int k = -2; k <= 2; ++k) {
      sim::SimVector y = r.final_y;
      if (k != 0) {
        ode::runge_kutta4<sim::SimVector> rk4;
        const int n = static_cast<int>(std::lround(std::abs(k) * h / delta));
        const double dt = (k > 0 ? 1 : -1) * delta;
        double t = t0;
        for (int i = 0; i < n; ++i, t += dt) rk4.do_step(rhs, y, t, dt);
      }
      f[k + 2] = sim::control_at(sc, reg, y, t0 + k * h).x_star;
    }
    const Vec3<double> fd = (f[0] - 8.0 * f[1] + 8.0 * f[3] - f[4]) / (12.0 * h);
    const Vec3<double> ad = sim::control_at(sc, reg, r.final_y, t0).x_star_dot;
    INFO("t0 = " << t0 << " ad = " << ad.transpose() << " fd = " << fd.transpose());
    for (int j = 0; j < 3; ++j) REQUIRE(std::fabs(ad(j) - fd(j)) <= 1e-5 * (1 + std::fabs(ad(j))));
  }
}

TEST_CASE("runs are bitwise reproducible", "[sim]") {
  const sim::Scenario sc = nominal(sim::PlantKind::kPhysical);
  sim::SimOptions o;
  o.t_end = 5.5;
  const sim::SimResult a = simulate(sc, o), b = simulate(sc, o);
  REQUIRE(a.final_y == b.final_y);
  REQUIRE(a.stats.steps == b.stats.steps);
}

TEST_CASE("saturation: |tau_psi| <= tau_max, events located", "[sim]") {
  sim::Scenario sc =
      sim::load_scenario(SKATEPROOF_SOURCE_DIR "/data/scenarios/paper-section5-saturated.toml");
  sim::SimOptions o;
  o.t_end = 8.0;
  const sim::SimResult r = simulate(sc, o);
  REQUIRE(r.stats.sat_on > 0);
  REQUIRE(r.stats.sat_off > 0);
  for (const sim::Sample& s : r.samples) REQUIRE(std::fabs(s.tau_psi) <= 300.0 * (1 + 1e-12));
  bool saturated = false;
  for (const sim::Sample& s : r.samples) saturated |= s.sat_gain < 1;
  REQUIRE(saturated);
}
