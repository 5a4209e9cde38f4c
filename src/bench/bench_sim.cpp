/// Benchmark: wall time of the Section V runs (friction; friction + τ_max = 300) at the
/// scenario tolerance, and the convergence reached (final pose change under 100× tighter
/// tolerances). Usage: skateproof_bench_sim [SCENARIO.toml ...] (defaults: data/scenarios).
#include <cmath>
#include <ctime>
#include <cstdio>
#include <string>
#include <vector>

#include "skateproof/sim/closed_loop.hpp"
#include "skateproof/sim/scenario.hpp"

int main(int argc, char** argv) {
  using namespace skateproof;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) files.emplace_back(argv[i]);
  if (files.empty())
    files = {"data/scenarios/paper-section5.toml", "data/scenarios/paper-section5-saturated.toml"};
  try {
    for (const std::string& f : files) {
      const sim::Scenario sc = sim::load_scenario(f);
      sim::SimOptions o;
      o.record = false;
      double best = 1e300, best_cpu = 1e300;
      sim::SimResult r;
      for (int rep = 0; rep < 3; ++rep) {  // best of 3 wall and CPU times
        const std::clock_t c0 = std::clock();
        r = sim::simulate(sc, o);
        best_cpu = std::min(best_cpu, double(std::clock() - c0) / CLOCKS_PER_SEC);
        best = std::min(best, r.stats.seconds);
      }
      o.tol_scale = 0.01;
      const sim::SimResult t = simulate(sc, o);
      const double dpos = std::hypot(r.final_s(idx::x1) - t.final_s(idx::x1),
                                     r.final_s(idx::x2) - t.final_s(idx::x2));
      const double dth = std::fabs(r.final_s(idx::x3) - t.final_s(idx::x3));
      std::printf(
          "%s: %.3f s wall, %.3f s CPU (best of 3), %ld steps, %ld rhs, sat on/off %d/%d; "
          "final pose change at 100x tighter tol: %.3g m, %.3g rad (%.3f s)\n",
          f.c_str(), best, best_cpu, r.stats.steps, r.stats.rhs_evals, r.stats.sat_on,
          r.stats.sat_off, dpos, dth, t.stats.seconds);
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
