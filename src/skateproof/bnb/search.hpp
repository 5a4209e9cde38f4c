#pragma once
/// Branch and bound over dyadic boxes: a guaranteed lower bound L on min F over a box domain,
/// and U, the smallest value of F proven at a point (so min F ∈ [L, U]).
///
/// Each box is bounded by one of the enclosure forms of forms.hpp (EngineOptions::form); the
/// loop below keeps the boxes in a heap, splits the lowest in batches, and stops by the rules
/// of Stop (cells.hpp). Search order is best-first on the lower bound, ties broken by the cell,
/// so the result does not depend on timing or thread count (except when the seconds budget is
/// the one that stops it).
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <stdexcept>
#include <vector>

#include "skateproof/bnb/cells.hpp"
#include "skateproof/bnb/forms.hpp"
#include "skateproof/scalar/interval.hpp"

namespace skateproof::bnb {

namespace detail {

/// A box of the heap: its cell, proven bound and the dimension to split.
template <int D>
struct Node {
  Cell<D> cell;
  double lower;
  int split;
};

/// The heap's order: lowest bound first, ties broken by the cell (deterministic).
template <int D>
struct Greater {
  bool operator()(const Node<D>& a, const Node<D>& b) const {
    if (a.lower != b.lower) return a.lower > b.lower;
    for (int d = 0; d < D; ++d)
      if (a.cell.level[d] != b.cell.level[d]) return a.cell.level[d] > b.cell.level[d];
    for (int d = 0; d < D; ++d)
      if (a.cell.index[d] != b.cell.index[d]) return a.cell.index[d] > b.cell.index[d];
    return false;
  }
};

/// What one box evaluation learns: the node, and the rigorous point values (merged into U in
/// a fixed order, so parallel evaluation stays deterministic).
template <int D, std::size_t K>
struct Evaluated {
  Node<D> node;
  PointLog<D, K> log;
};

/// The cells of the initial uniform split, levels lv, the last dimension fastest.
template <int D>
std::vector<Cell<D>> initial_cells(const std::array<int, D>& lv) {
  std::uint64_t n = 1;
  for (int d = 0; d < D; ++d) n <<= lv[d];
  std::vector<Cell<D>> cells(n);
  for (std::uint64_t k = 0; k < n; ++k) {
    std::uint64_t r = k;
    for (int d = D - 1; d >= 0; --d) {
      cells[k].level[d] = std::uint8_t(lv[d]);
      cells[k].index[d] = std::uint32_t(r & ((1u << lv[d]) - 1));
      r >>= lv[d];
    }
  }
  return cells;
}

/// The dimension of n to split: its own choice, or where that one is at kMaxLevel the least
/// refined one that is not; −1 if every dimension is at kMaxLevel.
template <int D>
int split_dimension(const Node<D>& n) {
  if (n.cell.level[n.split] < kMaxLevel) return n.split;
  int d2 = -1;
  for (int d = 0; d < D; ++d)
    if (n.cell.level[d] < kMaxLevel && (d2 < 0 || n.cell.level[d] < n.cell.level[d2])) d2 = d;
  return d2;
}

}  // namespace detail

/// Minimises F over dom. F must provide `template <class T> R operator()(const std::array<T,
/// D>&) const` with R = T or std::array<T, K>; the engine minimises F (or min_k F_k). The
/// result is the same for any thread count (unless max_seconds stops it).
template <int D, typename F>
EngineResult<D> minimize(const F& fn, const BoxDomain<D>& dom, const EngineOptions& opt) {
  constexpr std::size_t K = kComponents<D, F>;
  using Node = detail::Node<D>;
  using Out = detail::Evaluated<D, K>;
  EngineResult<D> res;
  const auto t0 = std::chrono::steady_clock::now();

  auto merge = [&](const Out& out) {
    // The heap's order (Greater) and U need ordered doubles; the interval layer never gives a
    // NaN bound (interval.hpp, IntervalChecking), so one here is a bug, not a result.
    if (std::isnan(out.node.lower))
      throw std::logic_error("branch and bound: a NaN lower bound from the interval layer");
    for (int i = 0; i < out.log.n; ++i) {
      const PointValue<D>& r = out.log.pts[i];
      if (std::isnan(r.lo) || std::isnan(r.up))
        throw std::logic_error("branch and bound: a NaN point value from the interval layer");
      if (r.up < res.min_upper) res.min_upper = r.up, res.u_point = r.q;
      if (r.lo > res.max_point_lower) res.max_point_lower = r.lo, res.max_point = r.q;
    }
    ++res.boxes;
  };
  auto evaluate = [&](const Cell<D>& c, double target) -> Out {
    // Upward rounding for the whole evaluation, so its interval operations need no mode
    // switch (interval.hpp); the forms' doubles are heuristics (forms.hpp).
    const UpwardRoundingScope upward;
    Out out;
    const Enclosure e = enclose<D, K>(fn, opt.form, box_of(dom, c), dom, target, out.log);
    out.node = Node{c, e.lower, e.split};
    return out;
  };
  std::vector<Out> outs;
  auto evaluate_all = [&](const std::vector<Cell<D>>& cs, double target) {
    outs.assign(cs.size(), Out{});
    tbb::parallel_for(std::size_t(0), cs.size(),
                      [&](std::size_t i) { outs[i] = evaluate(cs[i], target); });
  };

  std::priority_queue<Node, std::vector<Node>, detail::Greater<D>> heap;
  std::array<int, D> lv;
  for (int d = 0; d < D; ++d)
    lv[d] = d < int(opt.init_levels.size()) ? opt.init_levels[d] : opt.init_level;
  std::vector<Cell<D>> cells = detail::initial_cells<D>(lv);
  evaluate_all(cells, -std::numeric_limits<double>::infinity());
  for (const Out& o : outs) merge(o), heap.push(o.node);

  // Batches of the kBatch lowest boxes are split and their children evaluated in parallel;
  // the batch depends only on the heap, never on the thread count.
  constexpr std::size_t kBatch = 32;
  std::vector<Node> parents;
  // Boxes at kMaxLevel in every dimension: they keep their proven bounds (in L and the
  // leaves) while the search goes on with the others.
  std::vector<Node> stuck;
  double target = -std::numeric_limits<double>::infinity();
  for (;;) {
    if (opt.stop_when_negative && res.min_upper < 0) {
      res.stop = Stop::kNegative;
      break;
    }
    target = res.min_upper - opt.tolerance * std::fabs(res.min_upper);
    if (heap.empty() || heap.top().lower >= target) {
      res.stop = Stop::kConverged;
      for (const Node& n : stuck)
        if (n.lower < target) res.stop = Stop::kDepthLimit;
      break;
    }
    if (res.boxes >= opt.max_boxes) {
      res.stop = Stop::kBoxBudget;
      break;
    }
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (secs > opt.max_seconds) {
      res.stop = Stop::kTimeBudget;
      break;
    }
    parents.clear();
    cells.clear();
    while (parents.size() < kBatch && !heap.empty() && heap.top().lower < target) {
      Node n = heap.top();
      heap.pop();
      n.split = detail::split_dimension(n);
      if (n.split < 0) {  // no dimension can be refined
        stuck.push_back(n);
        continue;
      }
      const int d = n.split;
      parents.push_back(n);
      for (std::uint32_t half = 0; half < 2; ++half) {
        Cell<D> c = n.cell;
        c.level[d] = std::uint8_t(c.level[d] + 1);
        c.index[d] = 2 * c.index[d] + half;
        cells.push_back(c);
      }
    }
    if (cells.empty()) continue;  // only depth-limited boxes were taken: decide at the top
    evaluate_all(cells, target);
    for (std::size_t i = 0; i < outs.size(); ++i) {
      merge(outs[i]);
      Node child = outs[i].node;
      // Both the parent's and the child's bounds are proven for the child.
      child.lower = std::max(child.lower, parents[i / 2].lower);
      heap.push(child);
    }
  }
  res.min_lower = heap.empty() ? std::numeric_limits<double>::infinity() : heap.top().lower;
  res.leaves.reserve(heap.size() + stuck.size());
  for (const Node& n : stuck) {
    res.min_lower = std::min(res.min_lower, n.lower);
    if (n.lower < target) ++res.depth_limited;
    res.leaves.push_back(Leaf<D>{n.cell, n.lower});
  }
  while (!heap.empty()) {
    res.leaves.push_back(Leaf<D>{heap.top().cell, heap.top().lower});
    heap.pop();
  }
  return res;
}

}  // namespace skateproof::bnb
