/// Benchmark: runs per second of a campaign on 1 and 2 threads (the scaling), with the
/// campaign's bounds checked as `montecarlo` does; the projected time of the whole campaign on
/// 2 threads; and on a few runs, the change of the observed tail maxima and of the window
/// ratios (what decides a violation, and what kSlackRel/kSlackAbs must dominate) under 100×
/// tighter tolerances, and of the tail maxima on a 10× finer sample grid.
/// CPU-s/run is the process CPU time over the runs (on 1 thread: the cost of one run; on 2,
/// what the load steals shows as wall time, not as CPU time).
/// Usage: skateproof_bench_campaign CAMPAIGN.toml [RUNS] (default 40 runs per thread count).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <time.h>
#include <string>

#include "skateproof/campaign/campaign.hpp"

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
    // The campaign's own bounds (as `montecarlo` computes them), so that the timing includes
    // the per-sample checks and the tolerance study sees the decision quantity.
    const Predicted p = predict(c);
    const std::string dir =
        (std::filesystem::temp_directory_path() / "skateproof_bench_campaign").string();
    double rate[3] = {0, 0, 0};
    long steps = 0, budget = 0;
    for (int th : {1, 2}) {
      std::filesystem::remove_all(dir);
      ExecOptions o;
      o.out = dir;
      o.threads = th;
      timespec c0{}, c1{};
      clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c0);
      const auto t0 = std::chrono::steady_clock::now();
      const ExecResult r = execute(c, p, o);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c1);
      const double cpu = double(c1.tv_sec - c0.tv_sec) + 1e-9 * double(c1.tv_nsec - c0.tv_nsec);
      rate[th] = double(r.records.size()) / s;
      steps = budget = 0;
      for (const RunRecord& x : r.records) {
        steps += x.steps;
        budget += x.status != RunStatus::kOk;
      }
      std::printf(
          "%s: %ld runs of %.1f s on %d thread(s): %.2f s wall, %.2f runs/s, %.3f CPU-s/run, "
          "%.0f steps/run, %ld not ok\n",
          argv[1], long(r.records.size()), c.t_end, th, s, rate[th], cpu / double(r.records.size()),
          double(steps) / double(r.records.size()), budget);
    }
    std::printf("scaling 1 -> 2 threads: %.2fx; projected 1000 runs on 2 threads: %.0f s\n",
                rate[2] / rate[1], 1000 / rate[2]);
    // Tolerance study: observed limsups at the campaign tolerance and at 100× tighter.
    // The tail maxima and the window ratios (observed/bound, largest over the window: what
    // decides a violation, with kSlackRel/kSlackAbs) at the campaign tolerance and 100×
    // tighter, and the same at a 10× finer sample grid (the samples' share of the change).
    double dmax[kQuantities] = {0, 0, 0, 0}, rmax[kQuantities] = {0, 0, 0, 0},
           vmax[kQuantities] = {0, 0, 0, 0}, smax[kQuantities] = {0, 0, 0, 0},
           fsmax[kQuantities] = {0, 0, 0, 0}, frmax[kQuantities] = {0, 0, 0, 0};
    Campaign tight = c, fine = c;
    tight.abs_tol *= 0.01;
    tight.rel_tol *= 0.01;
    tight.max_steps *= 100;
    fine.sample *= 0.1;
    Campaign fine_tight = tight;
    fine_tight.sample = fine.sample;
    const MakeWindow window = [&p](double delta, double z_g_t1) {
      return window_bound(p, delta, z_g_t1);
    };
    const long k = std::min(c.runs, 4L);
    for (long i = 0; i < k; ++i) {
      const auto a = run_one(c, i, {}, nullptr, window), b = run_one(tight, i, {}, nullptr, window),
                 f = run_one(fine, i, {}, nullptr, window),
                 ft = run_one(fine_tight, i, {}, nullptr, window);
      if (!a || !b || !f || !ft || a->status != RunStatus::kOk || b->status != RunStatus::kOk ||
          f->status != RunStatus::kOk || ft->status != RunStatus::kOk)
        continue;
      for (std::size_t q = 0; q < kQuantities; ++q) {
        vmax[q] = std::max(vmax[q], a->observed[q]);
        dmax[q] = std::max(dmax[q], std::fabs(a->observed[q] - b->observed[q]));
        smax[q] = std::max(smax[q], std::fabs(a->observed[q] - f->observed[q]));
        fsmax[q] = std::max(fsmax[q], std::fabs(f->observed[q] - ft->observed[q]));
        if (std::isfinite(f->window_ratio[q]) && std::isfinite(ft->window_ratio[q]))
          frmax[q] = std::max(frmax[q], std::fabs(f->window_ratio[q] - ft->window_ratio[q]));
        if (std::isfinite(a->window_ratio[q]) && std::isfinite(b->window_ratio[q]))
          rmax[q] = std::max(rmax[q], std::fabs(a->window_ratio[q] - b->window_ratio[q]));
      }
    }
    std::printf(
        "tail maxima of %ld runs: x4~ %.3g, x5~ %.3g, z_g %.3g, g~ %.3g (largest)\n"
        "  largest change under 100x tighter tolerances: x4~ %.2g, x5~ %.2g, z_g %.2g, g~ %.2g\n"
        "  largest change on a 10x finer sample grid:     x4~ %.2g, x5~ %.2g, z_g %.2g, g~ %.2g\n"
        "  largest change of the window ratios under 100x tighter tolerances: "
        "x4~ %.2g, x5~ %.2g, z_g %.2g, g~ %.2g (0 where nothing is claimed)\n"
        "  on the finer grid, under 100x tighter tolerances: tail maxima x4~ %.2g, x5~ %.2g, "
        "z_g %.2g, g~ %.2g; window ratios x4~ %.2g, x5~ %.2g, z_g %.2g, g~ %.2g\n",
        k, vmax[0], vmax[1], vmax[2], vmax[3], dmax[0], dmax[1], dmax[2], dmax[3], smax[0], smax[1],
        smax[2], smax[3], rmax[0], rmax[1], rmax[2], rmax[3], fsmax[0], fsmax[1], fsmax[2],
        fsmax[3], frmax[0], frmax[1], frmax[2], frmax[3]);
    std::filesystem::remove_all(dir);
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
