/// Benchmark of the MPI distribution (docs/mpi.md): runs per second of a campaign through
/// rank 0's dispatcher, and rank 0's own cost per work unit.
/// Usage: [mpirun -np N] bench_mpi CAMPAIGN.toml [RUNS] [EMPTY_UNITS]
///   one process: the campaign's runs on 1 thread (execute, as `montecarlo --threads 1`);
///   N ranks: rank 0 dispatches RUNS runs to N-1 workers of 1 thread each and writes every
///   record to a runs.rec (RecordLog) as montecarlo does, then EMPTY_UNITS units that compute
///   nothing (the dispatch round trip alone). "busy" is rank 0's time receiving, decoding,
///   recording and sending, not its waiting.
#include <tbb/global_control.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "skateproof/dist/transport.hpp"
#include "skateproof/campaign/campaign.hpp"

int main(int argc, char** argv) {
  using namespace skateproof;
  using namespace skateproof::campaign;
  namespace dist = skateproof::dist;
  const dist::Session mpi;
  if (argc < 2) {
    if (mpi.rank() == 0) std::fprintf(stderr, "usage: %s CAMPAIGN.toml [RUNS] [EMPTY]\n", argv[0]);
    return 2;
  }
  try {
    Campaign c = load_campaign(argv[1]);
    c.runs = std::min(c.runs, argc > 2 ? std::stol(argv[2]) : 40L);
    const long empty = argc > 3 ? std::stol(argv[3]) : 20000;
    Predicted p;  // no bounds needed for timing
    p.upper.fill(INFINITY);
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 1);
    const std::string dir = (std::filesystem::temp_directory_path() /
                             ("skateproof_bench_mpi_" + std::to_string(::getpid())))
                                .string();
    ExecOptions o;
    o.out = dir;
    o.threads = 1;
    const auto now = [] { return std::chrono::steady_clock::now(); };
    const auto secs = [&](auto t0) { return std::chrono::duration<double>(now() - t0).count(); };
    if (!mpi.distributed()) {
      std::filesystem::remove_all(dir);
      const auto t0 = now();
      const ExecResult r = execute(c, p, o);
      const double s = secs(t0);
      std::printf("1 rank, 1 thread: %ld runs in %.2f s: %.3f runs/s\n", long(r.records.size()), s,
                  double(r.records.size()) / s);
      std::filesystem::remove_all(dir);
      return 0;
    }
    if (mpi.rank() != 0) {
      dist::serve(mpi, 1, [&](const std::string& u, const std::atomic<bool>& cancel) {
        if (u == "e") return std::string("e");
        const auto r = run_one(c, std::stol(u), {}, &cancel, {});
        return r ? format_record(*r) : std::string();
      });
      return 0;
    }
    std::filesystem::remove_all(dir);
    RecordLog log(c, p, o);
    std::vector<std::string> units;
    for (long i : log.pending()) units.push_back(std::to_string(i));
    dist::Dispatcher d(mpi);
    auto t0 = now();
    d.round(units, [&](std::size_t, std::string&& line) { log.append(parse_record(line)); });
    const double s = secs(t0);
    const dist::DispatchStats a = d.stats();
    std::printf(
        "%d ranks (%d workers, 1 thread each): %ld runs in %.2f s: %.3f runs/s; rank 0 busy "
        "%.1f us/run (%ld chunks)\n",
        mpi.size(), mpi.size() - 1, a.units, s, double(a.units) / s,
        1e6 * a.busy_seconds / double(a.units), a.chunks);
    std::vector<std::string> nothing(std::size_t(empty), "e");
    t0 = now();
    d.round(nothing, [](std::size_t, std::string&&) {});
    const double e = secs(t0);
    const dist::DispatchStats b = d.stats();
    const long eu = b.units - a.units;
    std::printf(
        "  empty units: %ld in %.3f s: %.0f units/s through rank 0; rank 0 busy %.2f us/unit "
        "(%ld chunks)\n",
        eu, e, double(eu) / e, 1e6 * (b.busy_seconds - a.busy_seconds) / double(eu),
        b.chunks - a.chunks);
    std::filesystem::remove_all(dir);
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
