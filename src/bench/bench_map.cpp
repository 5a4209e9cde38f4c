// Throughput of `skateproof map`: cells classified per second on N threads,
// against the table's unit of work, certify() of one parameter set, on a uniform grid of the slice.
//   bench_map [SLICE.toml] [--threads N] [--sets K]
// Prints figures; not a timed test.
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "guard.hpp"
#include "skateproof/certify/certify.hpp"
#include "skateproof/certify/paving.hpp"
#include "skateproof/cli/slice_file.hpp"

using namespace skateproof;

static int run(int argc, char** argv) {
  std::string path = std::string(SKATEPROOF_SOURCE_DIR) + "/data/slices/paper-neighbourhood.toml";
  int threads = 2;
  std::size_t sets = 64;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--threads" && i + 1 < argc)
      threads = std::atoi(argv[++i]);
    else if (a == "--sets" && i + 1 < argc)
      sets = std::size_t(std::atol(argv[++i]));
    else
      path = a;
  }
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
  const certify::Slice s = cli::load_slice(path);

  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const certify::MapResult m = certify::build_map(s);
  const double secs = std::chrono::duration<double>(clock::now() - t0).count();
  std::size_t n[3] = {0, 0, 0};
  for (const auto& c : m.leaves) ++n[int(c.status)];
  const double cps = double(m.cells_classified) / secs;
  std::printf(
      "map %s, %d threads: %zu leaves (%zu transverse, %zu not, %zu undecided), "
      "%llu cells classified, %llu boxes in %.2f s\n",
      path.c_str(), threads, m.leaves.size(), n[0], n[1], n[2],
      static_cast<unsigned long long>(m.cells_classified), static_cast<unsigned long long>(m.boxes),
      secs);
  // A cell answers, for every parameter in it, what a table row answers for one (one set per
  // μ value, both signs): so one classified cell is worth at least |μ| table sets.
  std::printf("  %.1f cells/s; table-equivalent %.1f sets/s (cells/s x %zu mu values)\n", cps,
              cps * double(s.mu.size()), s.mu.size());

  // The table's unit of work over the same slice: certify() of one set, as `skateproof table`
  // runs it (no constants, 20000 boxes per case), at the centres of a uniform g × g grid.
  const std::size_t g = std::max<std::size_t>(1, std::size_t(std::lround(std::sqrt(double(sets)))));
  const std::size_t k = g * g;
  certify::CertifyOptions co;
  co.max_boxes = 20000;
  co.max_seconds = 1e9;
  std::vector<model::Params> ps(k);
  for (std::size_t i = 0; i < k; ++i) {
    const double x = s.x.lo + (s.x.hi - s.x.lo) * (double(i / g) + 0.5) / double(g);
    const double y = s.y.lo + (s.y.hi - s.y.lo) * (double(i % g) + 0.5) / double(g);
    const auto e = certify::slice_eps(s, x, y);
    ps[i].transverse =
        model::TransverseConfig{e[0], e[1], e[2], e[3], 0.6, 0.6, s.mu, s.sign_switch};
    ps[i].domain = s.domain;
  }
  const auto t1 = clock::now();
  tbb::parallel_for(std::size_t(0), k, [&](std::size_t i) { (void)certify::certify(ps[i], co); });
  const double s2 = std::chrono::duration<double>(clock::now() - t1).count();
  std::printf(
      "  certify() at the centres of a %zu x %zu grid of the slice (all %zu mu values each): "
      "%.1f sets/s = %.1f table rows/s\n",
      g, g, s.mu.size(), double(k) / s2, double(k * s.mu.size()) / s2);
  return 0;
}

int main(int argc, char** argv) {
  return skateproof::bench::guarded("bench_map", [&] { return run(argc, argv); });
}
