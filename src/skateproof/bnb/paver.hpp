#pragma once
/// A regular paver (after Codac's): a test says of a cell of the unit cube, in index space,
/// yes, no or unknown; "yes" and "no" cells are kept, "unknown" ones are bisected in every
/// dimension (2^D children) down to a maximum depth, where they are kept as they are. The
/// cells of one depth form a round, tested together (in parallel, or by any other means: the
/// round is a callback), so the paving and its order depend neither on the thread count nor on
/// how a round is done. The caller maps a cell (depth, index) to its box.
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <utility>
#include <vector>

#include "skateproof/bnb/cells.hpp"

namespace skateproof::bnb {

/// What a test says of a cell: the property holds on all of it, on none of it, or neither is
/// proven.
enum class Decision { kYes, kNo, kUnknown };

/// A cell of the regular paving: cell `index` of depth `depth` in every dimension, i.e.
/// ∏_d [index_d, index_d + 1]/2^depth of the unit cube.
template <int D>
using CellIndex = std::array<std::uint32_t, D>;

/// The cell's extents in dom (rigorous enclosures, BoxDomain::extent).
template <int D>
std::array<Interval, D> paving_box(const BoxDomain<D>& dom, int depth, const CellIndex<D>& id) {
  Cell<D> c;
  for (int d = 0; d < D; ++d) c.level[d] = std::uint8_t(depth), c.index[d] = id[d];
  std::array<Interval, D> x;
  for (int d = 0; d < D; ++d) x[d] = dom.extent(c, d);
  return x;
}

/// Where the paving starts and how deep it may go.
struct PaverOptions {
  int initial_depth = 3;  ///< the domain starts as 2^initial_depth cells per dimension
  int max_depth = 7;      ///< unknown cells are bisected no deeper than this
};

/// A kept cell and what its test returned.
template <int D, typename R>
struct PavedCell {
  int depth;
  CellIndex<D> index;
  R value;
};

/// The paving: the kept cells, sorted by position (their lower corner in units of the finest
/// cells, the first dimension most significant), and what it took.
template <int D, typename R>
struct Paving {
  std::vector<PavedCell<D, R>> leaves;
  std::uint64_t cells_tested = 0;  ///< leaves and the cells that were bisected
  bool stopped = false;            ///< `stop` said so: unknown cells were kept unsplit
};

/// One round: the values of the test on the cells of one depth, in the same order.
template <int D, typename R>
using PaverRound = std::function<std::vector<R>(int depth, const std::vector<CellIndex<D>>&)>;

/// The paver: all cells of initial_depth, then every cell that `decide` calls unknown bisected
/// into 2^D children (the first dimension's bit most significant) until max_depth, one call of
/// `round` per depth. After each round `stop()` (if given) is read once: when true, no cell is
/// bisected further, so the paving stays a paving.
template <int D, typename R>
Paving<D, R> pave(const PaverOptions& opt, const PaverRound<D, R>& round,
                  const std::function<Decision(const R&)>& decide,
                  const std::function<bool()>& stop = {}) {
  Paving<D, R> p;
  std::vector<CellIndex<D>> level;
  const std::uint32_t n0 = 1u << opt.initial_depth;
  std::uint64_t n = 1;
  for (int d = 0; d < D; ++d) n *= n0;
  for (std::uint64_t k = 0; k < n; ++k) {
    CellIndex<D> id;
    std::uint64_t r = k;
    for (int d = D - 1; d >= 0; --d) id[d] = std::uint32_t(r % n0), r /= n0;
    level.push_back(id);
  }
  for (int depth = opt.initial_depth; !level.empty(); ++depth) {
    std::vector<R> out = round(depth, level);
    if (out.size() != level.size()) throw std::logic_error("pave: cells per round");
    const bool stopped = stop && stop();
    p.stopped = p.stopped || stopped;
    p.cells_tested += level.size();
    std::vector<CellIndex<D>> next;
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (decide(out[i]) == Decision::kUnknown && depth < opt.max_depth && !stopped) {
        for (std::uint32_t k = 0; k < (1u << D); ++k) {
          CellIndex<D> c;
          for (int d = 0; d < D; ++d) c[d] = 2 * level[i][d] + ((k >> (D - 1 - d)) & 1u);
          next.push_back(c);
        }
      } else {
        p.leaves.push_back(PavedCell<D, R>{depth, level[i], std::move(out[i])});
      }
    }
    level = std::move(next);
  }
  // By position: the lower corner in units of the finest cells.
  auto key = [&](const PavedCell<D, R>& c) {
    std::array<std::uint64_t, D> k;
    for (int d = 0; d < D; ++d) k[d] = std::uint64_t(c.index[d]) << (opt.max_depth - c.depth);
    return k;
  };
  std::sort(p.leaves.begin(), p.leaves.end(),
            [&](const PavedCell<D, R>& a, const PavedCell<D, R>& b) { return key(a) < key(b); });
  return p;
}

/// What a caller of the parallel round can watch and stop.
template <int D, typename R>
struct ParallelRoundHooks {
  /// After each cell of a round (any thread, one at a time): the depth, cells done, in round.
  std::function<void(int depth, std::size_t done, std::size_t total)> progress;
  /// Once set, the round's remaining cells are not tested: `skip` gives their value (R{} if
  /// there is no skip).
  const std::atomic<bool>* cancel = nullptr;
  std::function<R(int depth, const CellIndex<D>&)> skip;
  std::atomic<std::uint64_t>* skipped = nullptr;  ///< counts the skipped cells, if given
};

/// A round that tests the cells in parallel (oneTBB), each value at its cell's position.
template <int D, typename R>
PaverRound<D, R> parallel_round(std::function<R(int depth, const CellIndex<D>&)> test,
                                ParallelRoundHooks<D, R> hooks = {}) {
  return [test = std::move(test), hooks = std::move(hooks)](
             int depth, const std::vector<CellIndex<D>>& cells) {
    std::vector<R> out(cells.size());
    std::atomic<std::size_t> done{0};
    std::mutex report;
    tbb::parallel_for(std::size_t(0), cells.size(), [&](std::size_t k) {
      if (hooks.cancel && hooks.cancel->load()) {
        out[k] = hooks.skip ? hooks.skip(depth, cells[k]) : R{};
        if (hooks.skipped) ++*hooks.skipped;
        return;
      }
      out[k] = test(depth, cells[k]);
      const std::size_t d = ++done;
      if (hooks.progress) {
        const std::lock_guard<std::mutex> lock(report);
        hooks.progress(depth, d, cells.size());
      }
    });
    return out;
  };
}

}  // namespace skateproof::bnb
