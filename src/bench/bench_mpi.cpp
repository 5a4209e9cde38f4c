/// Benchmark of the MPI distribution (docs/mpi.md): runs per second of a campaign through
/// rank 0's dispatcher, and rank 0's own cost per work unit.
/// Usage: [mpirun -np N] bench_mpi CAMPAIGN.toml [RUNS] [EMPTY_UNITS] [THREADS]
///   one process: the campaign's runs on THREADS threads (execute, as `montecarlo --threads`);
///   N ranks: rank 0 dispatches RUNS runs to N-1 workers of THREADS threads and writes every
///   record to a runs.rec (RecordLog) as montecarlo does, then EMPTY_UNITS units that compute
///   nothing (the dispatch round trip alone). "busy" is rank 0's time receiving, decoding,
///   recording and sending, not its waiting; the workers' compute time per run (max/mean) and
///   the runs' integrator steps (max/mean) say how uneven the units are. "occupancy" is the
///   runs' compute time over threads x wall time: 1 when no thread ever waits (on a loaded
///   machine both sides are inflated alike, so it compares better than the wall times).
/// Usage: bench_mpi CAMPAIGN.toml --tail RUNS.rec N
///   rank 0's serial tail at N records: N records made from those of RUNS.rec (a real campaign's,
///   indices renumbered), each parsed and appended to a runs.rec as rank 0 does, then the
///   summary and the outputs (runs.csv, summary.json, histograms with gnuplot), each timed.
#include <tbb/global_control.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "skateproof/dist/transport.hpp"
#include "skateproof/campaign/campaign.hpp"

namespace {

// Rank 0's serial work at n records (see the usage above).
int tail(skateproof::campaign::Campaign c, const std::string& rec, long n) {
  using namespace skateproof::campaign;
  const RecordFile rf = read_record_file(rec);
  if (rf.records.empty()) throw skateproof::InputError(rec + ": (file): no records");
  c.runs = n;
  const Predicted p = predicted_from_meta(rf.meta);
  const std::string dir = (std::filesystem::temp_directory_path() /
                           ("skateproof_bench_tail_" + std::to_string(::getpid())))
                              .string();
  std::filesystem::remove_all(dir);
  ExecOptions o;
  o.out = dir;
  const auto now = [] { return std::chrono::steady_clock::now(); };
  const auto secs = [&](auto t0) { return std::chrono::duration<double>(now() - t0).count(); };
  std::vector<std::string> lines;
  for (long i = 0; i < n; ++i) {
    RunRecord r = rf.records[std::size_t(i) % rf.records.size()];
    r.index = i;
    lines.push_back(format_record(r));
  }
  ExecResult res;
  double append = 0;
  {
    RecordLog log(c, p, o);
    const auto t0 = now();
    for (const std::string& l : lines) log.append(parse_record(l));
    append = secs(t0);
    res = log.finish(false);
  }
  const nlohmann::ordered_json meta = rf.meta;
  auto t0 = now();
  const nlohmann::ordered_json s = summarize(meta, res.records);
  const double summary = secs(t0);
  t0 = now();
  const bool plotted = write_outputs(dir, meta, res.records, s);
  const double outputs = secs(t0);
  std::printf(
      "%ld records: parse + append %.3f s (%.1f us/record), summary %.3f s, outputs %.3f s "
      "(gnuplot %s); tail after the last record %.3f s\n",
      n, append, 1e6 * append / double(n), summary, outputs, plotted ? "ok" : "failed",
      summary + outputs);
  std::filesystem::remove_all(dir);
  return 0;
}

}  // namespace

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
    if (argc == 5 && std::string(argv[2]) == "--tail") return tail(c, argv[3], std::stol(argv[4]));
    c.runs = std::min(c.runs, argc > 2 ? std::stol(argv[2]) : 40L);
    const long empty = argc > 3 ? std::stol(argv[3]) : 20000;
    const int threads = argc > 4 ? std::stoi(argv[4]) : 1;
    Predicted p;  // no bounds needed for timing
    p.upper.fill(INFINITY);
    const std::string dir = (std::filesystem::temp_directory_path() /
                             ("skateproof_bench_mpi_" + std::to_string(::getpid())))
                                .string();
    ExecOptions o;
    o.out = dir;
    o.threads = threads;
    const auto now = [] { return std::chrono::steady_clock::now(); };
    const auto secs = [&](auto t0) { return std::chrono::duration<double>(now() - t0).count(); };
    if (!mpi.distributed()) {
      std::filesystem::remove_all(dir);
      double busy = 0;
      o.progress = [&](long, long, double run) { busy += run; };
      const auto t0 = now();
      const ExecResult r = execute(c, p, o);
      const double s = secs(t0);
      std::printf("1 rank, %d threads: %ld runs in %.2f s: %.3f runs/s; occupancy %.3f\n", threads,
                  long(r.records.size()), s, double(r.records.size()) / s,
                  busy / (double(threads) * s));
      std::filesystem::remove_all(dir);
      return 0;
    }
    if (mpi.rank() != 0) {
      dist::serve(mpi, threads, [&](const std::string& u, const std::atomic<bool>& cancel) {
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
    long steps_max = 0;
    double steps_sum = 0;
    for (const RunRecord& r : log.finish(false).records) {
      steps_max = std::max(steps_max, r.steps);
      steps_sum += double(r.steps);
    }
    std::printf(
        "%d ranks (%d workers, %d threads each): %ld runs in %.2f s: %.3f runs/s; occupancy "
        "%.3f; rank 0 busy %.1f us/run (%ld chunks); per run: compute mean %.3f s, max/mean "
        "%.2f; steps max/mean %.2f\n",
        mpi.size(), mpi.size() - 1, threads, a.units, s, double(a.units) / s,
        a.unit_seconds_sum / (double((mpi.size() - 1) * threads) * s),
        1e6 * a.busy_seconds / double(a.units), a.chunks, a.unit_seconds_sum / double(a.units),
        a.unit_seconds_max / (a.unit_seconds_sum / double(a.units)),
        double(steps_max) / (steps_sum / double(a.units)));
    if (empty == 0) {
      std::filesystem::remove_all(dir);
      return 0;
    }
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
