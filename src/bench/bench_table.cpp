// Throughput of `skateproof table`: the rows of a grid file, built by the table's own code
// (certify::build_table, the table's options: no max |det|, a box budget, no seconds budget),
// on N threads; the CPU time of the process and the wall time.
//   bench_table [GRID.toml] [--threads N] [--max-boxes B] [--repeats R]
// Issue 30's row: `bench_table data/grids/paper-neighbourhood.toml --threads 1 --max-boxes 20000`.
// Prints figures; not a timed test.
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "guard.hpp"
#include "skateproof/certify/table.hpp"
#include "skateproof/model/grid.hpp"

using namespace skateproof;

static int run(int argc, char** argv) {
  std::string path = std::string(SKATEPROOF_SOURCE_DIR) + "/data/grids/paper-neighbourhood.toml";
  int threads = 1, repeats = 3;
  unsigned long long max_boxes = 20000;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--threads" && i + 1 < argc)
      threads = std::stoi(argv[++i]);
    else if (a == "--max-boxes" && i + 1 < argc)
      max_boxes = std::stoull(argv[++i]);
    else if (a == "--repeats" && i + 1 < argc)
      repeats = std::stoi(argv[++i]);
    else
      path = a;
  }
  if (threads < 1 || repeats < 1 || max_boxes < 1)
    throw std::invalid_argument("--threads, --repeats and --max-boxes must be positive");
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
  const std::vector<model::Params> sets = model::load_grid(path);
  certify::CertifyOptions co;  // as cmd_table.cpp sets them
  co.max_det = false;
  co.max_boxes = max_boxes;
  co.max_seconds = 1e9;
  co.threads = 0;
  std::vector<double> cpu, wall;
  std::size_t certified = 0;
  unsigned long long boxes = 0;
  for (int r = 0; r < repeats; ++r) {
    const std::clock_t c0 = std::clock();
    const auto t0 = std::chrono::steady_clock::now();
    const auto rows = certify::build_table(sets, co);
    wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    cpu.push_back(double(std::clock() - c0) / CLOCKS_PER_SEC);
    certified = 0;
    boxes = 0;
    for (const auto& row : rows) {
      certified += row.verdict == "certified";
      boxes += row.boxes;
    }
  }
  std::sort(cpu.begin(), cpu.end());
  std::sort(wall.begin(), wall.end());
  const double c = cpu[cpu.size() / 2], w = wall[wall.size() / 2];
  std::printf(
      "bench_table %s, %d thread(s), max_boxes %llu: %zu sets (%zu certified), %llu boxes; "
      "median of %d: %.3f s CPU = %.1f sets/s CPU, %.3f s wall = %.1f sets/s\n",
      path.c_str(), threads, max_boxes, sets.size(), certified, boxes, repeats, c,
      double(sets.size()) / c, w, double(sets.size()) / w);
  return 0;
}

int main(int argc, char** argv) {
  return bench::guarded("bench_table", [&] { return run(argc, argv); });
}
