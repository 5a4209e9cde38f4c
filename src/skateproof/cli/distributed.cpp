#include "skateproof/cli/distributed.hpp"

#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>

#include <bit>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include "skateproof/io/wire.hpp"
#include "skateproof/scalar/interval.hpp"
#include "skateproof/campaign/records.hpp"

namespace skateproof::cli {
namespace {

// A unit that is an index: its decimal spelling.
std::vector<std::string> index_units(std::size_t n) {
  std::vector<std::string> u;
  u.reserve(n);
  for (std::size_t i = 0; i < n; ++i) u.push_back(std::to_string(i));
  return u;
}

// The chunk's units computed in parallel on this process's oneTBB pool.
template <class F>
std::vector<std::string> each(const std::vector<std::string>& units, F&& f) {
  std::vector<std::string> out(units.size());
  tbb::parallel_for(std::size_t(0), units.size(), [&](std::size_t k) { out[k] = f(units[k]); });
  return out;
}

}  // namespace

long worker_threads(int threads) {
  return threads > 0 ? threads : long(tbb::info::default_concurrency());
}

std::optional<campaign::ExecResult> run_campaign(const dist::Session& s,
                                                 const campaign::Campaign& c,
                                                 const campaign::Predicted& p,
                                                 const campaign::ExecOptions& o) {
  using namespace campaign;
  if (!s.distributed()) return execute(c, p, o);
  const auto window = [&p](double delta, double z_g_t1) { return window_bound(p, delta, z_g_t1); };
  if (s.rank() != 0) {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism,
                           std::size_t(worker_threads(o.threads)));
    dist::serve(s, worker_threads(o.threads), [&](const std::vector<std::string>& units) {
      return each(units, [&](const std::string& u) {
        const std::optional<RunRecord> r = run_one(c, std::stol(u), o.hooks, o.cancel, window);
        return r ? format_record(*r) : std::string();
      });
    });
    return std::nullopt;
  }
  // The dispatcher first: if the record file is refused (exit 2), its destructor still sends
  // the waiting workers home.
  std::optional<dist::Dispatcher> d(std::in_place, s);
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
                                                        const certify::TableHooks& hooks) {
  if (!s.distributed()) return certify::build_table(sets, co, hooks);
  if (s.rank() != 0) {
    dist::serve(s, worker_threads(threads), [&](const std::vector<std::string>& units) {
      return each(units, [&](const std::string& u) {
        return certify::to_wire(certify::table_row(sets.at(std::stoul(u)), co));
      });
    });
    return std::nullopt;
  }
  std::vector<certify::TableRow> rows(sets.size());
  dist::Dispatcher d(s);
  std::size_t done = 0;
  if (!d.round(index_units(sets.size()), [&](std::size_t k, std::string&& r) {
        rows[k] = certify::table_row_from_wire(r, sets[k]);
        if (hooks.progress) hooks.progress(++done, sets.size());
      }))
    throw std::logic_error("distribute: a table row came back unfinished");
  return rows;
}

std::optional<certify::MapResult> run_map(const dist::Session& s, const certify::Slice& slice,
                                          int threads, const certify::MapHooks& hooks) {
  if (!s.distributed()) return certify::build_map(slice, {}, hooks);
  if (s.rank() != 0) {
    const bool rounding = rounding_self_test();  // as build_map does before classifying
    // A unit is "depth ix iy"; the worker needs no other state of the round.
    dist::serve(s, worker_threads(threads), [&](const std::vector<std::string>& units) {
      if (!rounding)  // serve aborts the job (exit 4)
        throw std::runtime_error(
            "directed rounding does not work on this machine or build: refusing to certify");
      return each(units, [&](const std::string& u) {
        std::istringstream is(u);
        int depth = 0;
        std::uint32_t ix = 0, iy = 0;
        if (!(is >> depth >> ix >> iy)) throw std::logic_error("distribute: malformed cell unit");
        return certify::encode_cell(certify::classify_cell(slice, depth, ix, iy));
      });
    });
    return std::nullopt;
  }
  dist::Dispatcher d(s);
  return certify::build_map(
      slice, [&](int depth, const std::vector<std::array<std::uint32_t, 2>>& cells) {
        std::vector<std::string> units;
        for (const auto& c : cells)
          units.push_back(std::to_string(depth) + ' ' + std::to_string(c[0]) + ' ' +
                          std::to_string(c[1]));
        std::vector<certify::MapCell> out(cells.size());
        std::size_t done = 0;
        if (!d.round(units, [&](std::size_t k, std::string&& r) {
              out[k] = certify::decode_cell(r);
              if (hooks.progress) hooks.progress(depth, ++done, cells.size());
            }))
          throw std::logic_error("distribute: a map cell came back unfinished");
        return out;
      });
}

}  // namespace skateproof::cli
