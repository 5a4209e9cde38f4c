#include "skateproof/cli/distributed.hpp"

#include <tbb/info.h>

#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include "skateproof/campaign/records.hpp"
#include "skateproof/cli/command.hpp"
#include "skateproof/model/params.hpp"
#include "skateproof/scalar/interval.hpp"

namespace skateproof::cli {
namespace {

// A unit that is an index: its decimal spelling.
std::vector<std::string> index_units(std::size_t n) {
  std::vector<std::string> u;
  u.reserve(n);
  for (std::size_t i = 0; i < n; ++i) u.push_back(std::to_string(i));
  return u;
}

}  // namespace

long worker_threads(int threads) {
  return threads > 0 ? threads : long(tbb::info::default_concurrency());
}

void add_timing_options(CLI::App* sub, dist::Timing& t) {
  sub->add_option("--grace", t.grace_seconds,
                  "MPI: seconds rank 0 waits for the units in flight after a signal, and for the "
                  "workers' goodbyes at the end (docs/mpi.md)")
      ->check(real_in(0.0, 3600.0));
  sub->add_option("--stall-timeout", t.stall_seconds,
                  "MPI: seconds without a result after which a worker's units go to the others "
                  "(0: 10 times the longest unit seen, at least 30 s; docs/mpi.md)")
      ->check(real_in(0.0, 1e6));
}

std::optional<std::string> worker_start(const dist::Session& s) { return dist::await_start(s); }

void worker_input_error(const dist::Session& s, const InputError& e) {
  throw InputError(std::string(e.what()) + " (on MPI rank " + std::to_string(s.rank()) +
                   ", which rank 0 started after reading the same inputs)");
}

std::optional<campaign::ExecResult> run_campaign(const dist::Session& s,
                                                 const campaign::Campaign& c,
                                                 const campaign::Predicted& p,
                                                 const campaign::ExecOptions& o,
                                                 const dist::Timing& t) {
  using namespace campaign;
  if (!s.distributed()) return execute(c, p, o);
  const auto window = [&p](double delta, double z_g_t1) { return window_bound(p, delta, z_g_t1); };
  if (s.rank() != 0) {
    dist::serve(
        s, worker_threads(o.threads),
        [&](const std::string& u, const std::atomic<bool>& cancel) {
          const std::optional<RunRecord> r = run_one(c, std::stol(u), o.hooks, &cancel, window);
          return r ? format_record(*r) : std::string();
        },
        o.cancel);
    return std::nullopt;
  }
  // The dispatcher first: if the record file is refused (exit 2), or an append fails, its
  // destructor sends the workers home, and rank 0 can finalise and exit 2 cleanly.
  std::optional<dist::Dispatcher> d(std::in_place, s, t);
  RecordLog log(c, p, o);
  std::vector<std::string> units;
  for (long i : log.pending()) units.push_back(std::to_string(i));
  const bool complete = d->round(
      units,
      [&](std::size_t, std::string&& line) {
        log.append(parse_record(line));
        if (o.progress) o.progress(log.finished(), log.slice_runs(), 0.0);
      },
      o.cancel);
  d.reset();
  return log.finish(!complete);
}

std::optional<std::vector<certify::TableRow>> run_table(const dist::Session& s,
                                                        const std::vector<model::Params>& sets,
                                                        const certify::CertifyOptions& co,
                                                        int threads,
                                                        const certify::TableHooks& hooks,
                                                        const dist::Timing& t) {
  if (!s.distributed()) return certify::build_table(sets, co, hooks);
  if (s.rank() != 0) {
    dist::serve(
        s, worker_threads(threads),
        [&](const std::string& u, const std::atomic<bool>&) {
          return certify::to_wire(certify::table_row(sets.at(std::stoul(u)), co));
        },
        hooks.cancel);
    return std::nullopt;
  }
  std::vector<certify::TableRow> rows(sets.size());
  std::vector<bool> back(sets.size(), false);
  std::size_t done = 0;
  {
    dist::Dispatcher d(s, t);
    d.round(
        index_units(sets.size()),
        [&](std::size_t k, std::string&& r) {
          rows[k] = certify::table_row_from_wire(r, sets[k]);
          back[k] = true;
          if (hooks.progress) hooks.progress(++done, sets.size());
        },
        hooks.cancel);
  }
  for (std::size_t k = 0; k < sets.size(); ++k) {
    if (back[k]) continue;  // as build_table marks a row it skipped
    const auto& e = sets[k].transverse;
    rows[k].params = sets[k];
    rows[k].condition_38 = model::condition_38(e.eps1, e.eps2, e.eps3, e.eps4);
    rows[k].verdict = "interrupted";
  }
  return rows;
}

std::optional<certify::MapResult> run_map(const dist::Session& s, const certify::Slice& slice,
                                          int threads, const certify::MapHooks& hooks,
                                          const dist::Timing& t) {
  if (!s.distributed()) return certify::build_map(slice, {}, hooks);
  if (s.rank() != 0) {
    const bool rounding = rounding_self_test();  // as build_map does before classifying
    // A unit is "depth ix iy"; the worker needs no other state of the round.
    dist::serve(
        s, worker_threads(threads),
        [&](const std::string& u, const std::atomic<bool>&) {
          if (!rounding)  // serve aborts the job (exit 4)
            throw std::runtime_error(
                "directed rounding does not work on this machine or build: refusing to certify");
          std::istringstream is(u);
          int depth = 0;
          std::uint32_t ix = 0, iy = 0;
          if (!(is >> depth >> ix >> iy)) throw std::logic_error("distribute: malformed cell unit");
          return certify::encode_cell(certify::classify_cell(slice, depth, ix, iy));
        },
        hooks.cancel);
    return std::nullopt;
  }
  dist::Dispatcher d(s, t);
  std::atomic<bool> stopped{false};  // a round came back incomplete: the paving stops after it
  std::uint64_t skipped = 0;
  certify::MapHooks after;
  after.cancel = &stopped;
  certify::MapResult m = certify::build_map(
      slice,
      [&](int depth, const std::vector<std::array<std::uint32_t, 2>>& cells) {
        std::vector<std::string> units;
        for (const auto& c : cells)
          units.push_back(std::to_string(depth) + ' ' + std::to_string(c[0]) + ' ' +
                          std::to_string(c[1]));
        std::vector<certify::MapCell> out(cells.size());
        std::vector<bool> back(cells.size(), false);
        std::size_t done = 0;
        if (!d.round(
                units,
                [&](std::size_t k, std::string&& r) {
                  out[k] = certify::decode_cell(r);
                  back[k] = true;
                  if (hooks.progress) hooks.progress(depth, ++done, cells.size());
                },
                hooks.cancel))
          stopped = true;
        for (std::size_t k = 0; k < cells.size(); ++k) {
          if (back[k]) continue;  // undecided with 0 boxes, as build_map leaves a skipped cell
          certify::MapCell& c = out[k];
          c.depth = depth;
          c.ix = cells[k][0];
          c.iy = cells[k][1];
          const auto b = certify::cell_bounds(slice, depth, c.ix, c.iy);
          c.x_lo = b[0];
          c.x_hi = b[1];
          c.y_lo = b[2];
          c.y_hi = b[3];
          ++skipped;
        }
        return out;
      },
      after);
  m.cells_skipped = skipped;
  m.cells_classified -= skipped;
  return m;
}

}  // namespace skateproof::cli
