// The closed loop of the Appendix through the validated integrator (validated/closed_loop.hpp):
// the one templated formula agrees with the double simulator's right-hand side, and the float
// trajectory of the existing integrator lies inside the validated tube at every sample.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "skateproof/io/files.hpp"
#include "skateproof/validated/closed_loop.hpp"

using skateproof::Interval;
namespace v = skateproof::validated;
namespace sim = skateproof::sim;

namespace {

// data/scenarios/paper-section5-nominal.toml on model (10) (plant.model = "nominal").
sim::Scenario section5_nominal(double t_end) {
  const std::string path =
      std::string(SKATEPROOF_SOURCE_DIR) + "/data/scenarios/paper-section5-nominal.toml";
  std::string text = skateproof::io::read_file(path);
  const std::string from = "model = \"physical\"";
  text.replace(text.find(from), from.size(), "model = \"nominal\"");
  const std::string te = "t_end = 70.0";
  text.replace(text.find(te), te.size(), "t_end = " + std::to_string(t_end));
  return sim::parse_scenario(text, path);
}

}  // namespace

TEST_CASE("validated loop: the templated closed loop is the simulator's right-hand side",
          "[validated]") {
  const sim::Scenario sc = section5_nominal(10.0);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.8, 0.8);
  for (double t : {0.5, 6.0, 9.5}) {
    const sim::Regime r = sim::regime_between(sc, t, t, skateproof::Saturation::kOff);
    for (int n = 0; n < 5; ++n) {
      skateproof::ClState<double> s;
      for (int i = 0; i < skateproof::kStateDim; ++i) s(i) = u(rng);
      const sim::SimVector y = sim::from_closed_loop(sc, s);
      sim::SimVector dy;
      sim::closed_loop_rhs(sc, r, y, dy, t);
      const skateproof::ClState<double> d = sim::nominal_closed_loop(sc, r, s, t);
      for (int i = 0; i < skateproof::kStateDim; ++i) {
        INFO("t = " << t << ", component " << i);
        CHECK(std::fabs(d(i) - dy[std::size_t(i)]) <= 1e-12 * (1 + std::fabs(dy[std::size_t(i)])));
      }
    }
  }
}

TEST_CASE("validated loop: the float trajectory of Sec. V (nominal) lies in the tube",
          "[validated]") {
  const double t_end = 0.05;  // under 1 s of CPU (43 steps)
  sim::Scenario sc = section5_nominal(t_end);
  // The float run's distance outside the tube scales with its tolerance (6.7e-12 at 1e-13,
  // 1.1e-14 at 1e-14, as measured): it is the float run's error, not the tube's.
  sc.abs_tol = sc.rel_tol = 1e-13;
  sc.sample = 0.001;
  v::Options o = v::loop_options();  // simulate --validated's
  o.keep_steps = true;
  const v::LoopRun run = v::validate_closed_loop(sc, t_end, o);
  INFO("stop: " << run.stop_reason);
  REQUIRE(run.complete);
  const sim::SimResult fl = sim::simulate(sc);
  std::size_t k = 0, checked = 0;
  double worst = 0, outside = 0;
  for (const sim::Sample& smp : fl.samples) {
    while (k < run.steps.size() && run.steps[k].t1 < smp.t) ++k;
    REQUIRE(k < run.steps.size());
    const v::IVec<skateproof::kStateDim> at = run.steps[k].at(smp.t);
    for (int i = 0; i < skateproof::kStateDim; ++i) {
      const Interval& e = at[std::size_t(i)];
      // The float run is accurate to its tolerance, not to the tube's width (which is often
      // narrower): it must lie inside the tube widened by 100 times its tolerance (its global
      // error over 50 ms of ~10^3 steps), 1e-11 (1 + |x|), against states of size ~1.
      const double x = smp.s(i), margin = 1e-11 * (1 + std::fabs(x));
      const double out = std::max({0.0, e.lower() - x, x - e.upper()});
      INFO("t = " << smp.t << ", component " << i << ": " << x << " in " << e);
      REQUIRE(out <= margin);
      outside = std::max(outside, out);
      worst = std::max(worst, width(e));
    }
    ++checked;
  }
  CHECK(checked > 10);
  WARN("steps " << run.steps.size() << ", widest enclosure at a sample " << worst
                << ", float outside by at most " << outside << ", end width "
                << run.final.max_width() << ", " << run.seconds << " s");
}
