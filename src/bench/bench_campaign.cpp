/// Benchmark: runs per second of a campaign on 1 and 2 threads (the scaling), the projected
/// time of the whole campaign on 2 threads, and the change of the observed limsups under
/// 100× tighter tolerances on a few runs (what kSlackRel/kSlackAbs must dominate).
/// Usage: skateproof_bench_campaign CAMPAIGN.toml [RUNS] (default 40 runs per thread count).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "skateproof/sim/campaign/campaign.hpp"

int main(int argc, char** argv) {
  using namespace skateproof;
  using namespace skateproof::campaign;
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s CAMPAIGN.toml [RUNS]\n", argv[0]);
    return 2;
  }
  try {
    Campaign c = load_campaign(argv[1]);
    const long n = argc > 2 ? std::stol(argv[2]) : 40;
    c.runs = std::min(c.runs, n);
    Predicted p;  // no bounds needed for timing
    p.upper.fill(INFINITY);
    const std::string dir =
        (std::filesystem::temp_directory_path() / "skateproof_bench_campaign").string();
    double rate[3] = {0, 0, 0};
    long steps = 0, budget = 0;
    for (int th : {1, 2}) {
      std::filesystem::remove_all(dir);
      ExecOptions o;
      o.out = dir;
      o.threads = th;
      const auto t0 = std::chrono::steady_clock::now();
      const ExecResult r = execute(c, p, o);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      rate[th] = double(r.records.size()) / s;
      steps = budget = 0;
      for (const RunRecord& x : r.records) {
        steps += x.steps;
        budget += x.status != RunStatus::kOk;
      }
      std::printf(
          "%s: %ld runs of %.1f s on %d thread(s): %.2f s wall, %.2f runs/s, "
          "%.0f steps/run, %ld not ok\n",
          argv[1], long(r.records.size()), c.t_end, th, s, rate[th],
          double(steps) / double(r.records.size()), budget);
    }
    std::printf("scaling 1 -> 2 threads: %.2fx; projected 1000 runs on 2 threads: %.0f s\n",
                rate[2] / rate[1], 1000 / rate[2]);
    // Tolerance study: observed limsups at the campaign tolerance and at 100× tighter.
    double dmax[kQuantities] = {0, 0, 0, 0};
    Campaign tight = c;
    tight.abs_tol *= 0.01;
    tight.rel_tol *= 0.01;
    tight.max_steps *= 100;
    const long k = std::min(c.runs, 4L);
    for (long i = 0; i < k; ++i) {
      const auto a = run_one(c, i), b = run_one(tight, i);
      if (!a || !b || a->status != RunStatus::kOk || b->status != RunStatus::kOk) continue;
      for (int q = 0; q < kQuantities; ++q)
        dmax[q] =
            std::max(dmax[q], std::fabs(a->observed[std::size_t(q)] - b->observed[std::size_t(q)]));
    }
    std::printf(
        "largest change of the tail maxima under 100x tighter tolerances (%ld runs): "
        "x4~ %.2g, x5~ %.2g, z_g %.2g, g~ %.2g\n",
        k, dmax[0], dmax[1], dmax[2], dmax[3]);
    std::filesystem::remove_all(dir);
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
