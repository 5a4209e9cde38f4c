#pragma once
/// Branch and bound over dyadic boxes: a guaranteed lower bound L on min F over a box domain,
/// and U, the smallest value of F proven at a point (so min F ∈ [L, U]).
///
/// Enclosures: the value part of one autodiff-over-interval evaluation on the box is the
/// natural extension F(X); its derivative part encloses ∇F(X), which gives the mean-value form
/// F(m) + ∇F(X)·(X − m) with F(m) evaluated rigorously at the box midpoint m. The bound used
/// is the better of the two (both are proven, so is their intersection).
///
/// Boxes are dyadic cells: in dimension d, cell k of level ℓ is
/// lo_d + (hi_d − lo_d)·[k/2^ℓ, (k+1)/2^ℓ], so any partition is an exact integer object
/// (certificates, proofs/FORMAT.md). Search order is best-first on the lower bound, ties broken
/// by the cell, so the result does not depend on timing or thread count (except when the
/// seconds budget is the one that stops it).
#include <algorithm>
#include <array>
#include <cmath>
#include <chrono>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <tuple>
#include <type_traits>
#include <queue>
#include <stdexcept>

#include <tbb/parallel_for.h>
#include <vector>

#include "skateproof/scalar/autodiff.hpp"
#include "skateproof/scalar/interval.hpp"
#include "skateproof/scalar/interval_eigen.hpp"

namespace skateproof::certify {

template <int D>
struct Cell {
  std::array<std::uint8_t, D> level{};
  std::array<std::uint32_t, D> index{};
};

/// One dimension of the domain: [lo, hi] with lo, hi enclosures (e.g. [0, 2π]).
struct Axis {
  Interval lo, hi;
};

template <int D>
struct BoxDomain {
  std::array<Axis, D> axis;

  /// Rigorous enclosure of the cell's extent in dimension d.
  Interval extent(const Cell<D>& c, int d) const {
    const double scale = std::ldexp(1.0, -c.level[d]);  // exact power of two
    const Interval w = axis[d].hi - axis[d].lo;
    const Interval a = axis[d].lo + w * Interval(double(c.index[d])) * Interval(scale);
    const Interval b = axis[d].lo + w * Interval(double(c.index[d]) + 1.0) * Interval(scale);
    return Interval(a.lower(), b.upper());
  }
};

/// kNatural: F(X). kMeanValue: F(m) + ∇F(X)·(X − m). kBest: the better of the natural
/// extension and the mean-value form at Baumann's centre. kTaylor2: kBest, and where that does
/// not reach the current target, a second-order Taylor form with an interval Hessian from
/// nested autodiff, restricted to the face where F is monotone. (Measured on the paper's set:
/// kTaylor2 costs ~7x per box and saves few boxes, because the natural extension of the
/// Hessian is loose; kBest is the default. See bench_certify.)
enum class Form { kNatural, kMeanValue, kBest, kTaylor2 };

struct EngineOptions {
  double tolerance = 0.01;  // stop when (U − L) ≤ tolerance·|U|
  std::uint64_t max_boxes = 2'000'000;
  double max_seconds = 60;
  Form form = Form::kBest;
  int init_level = 3;               // initial uniform split per dimension (unless overridden)
  std::vector<int> init_levels;     // per-dimension initial levels (optional)
  bool stop_when_negative = false;  // stop as soon as a point with F < 0 is proven
};

/// Why a search stopped. kConverged: every box's bound is within the tolerance of U.
/// kNegative: a point with F < 0 is proven (stop_when_negative). kBoxBudget, kTimeBudget:
/// max_boxes, max_seconds reached. kDepthLimit: every box still below the target is a cell
/// of level kMaxLevel in every dimension (it cannot be split further); all other boxes were
/// searched to the end.
enum class Stop { kConverged, kNegative, kBoxBudget, kTimeBudget, kDepthLimit };

/// Deepest dyadic level of a cell in one dimension (2^31 cells: the index stays a uint32
/// when split; on [0, 2π] a cell is then 2.9e-9 wide, far above an ulp).
inline constexpr int kMaxLevel = 31;

template <int D>
struct Leaf {
  Cell<D> cell;
  double lower;  // proven: F ≥ lower on the cell
};

template <int D>
struct EngineResult {
  double L = -std::numeric_limits<double>::infinity();                // proven lower bound of min F
  double U = std::numeric_limits<double>::infinity();                 // F(u_point) ≤ U, proven
  std::array<double, D> u_point{};                                    // where U was found
  double max_point_lower = -std::numeric_limits<double>::infinity();  // F(p) ≥ this at p
  std::array<double, D> max_point{};
  Stop stop = Stop::kBoxBudget;
  std::uint64_t boxes = 0;          // box evaluations
  std::uint64_t depth_limited = 0;  // leaves at kMaxLevel in every dimension, below the target
  std::vector<Leaf<D>> leaves;      // the final partition with its proven bounds
};

/// The components of a value of F: F may return one scalar, or std::array<T, K> when the
/// quantity minimised is min_k F_k (each component gets its own enclosure; the box's bound is
/// the smallest of theirs, which is a proven lower bound of min_k F_k).
template <typename T>
std::array<T, 1> components(const T& v) {
  return {v};
}
template <typename T, std::size_t K>
const std::array<T, K>& components(const std::array<T, K>& v) {
  return v;
}

/// F must provide `template <class T> R operator()(const std::array<T, D>&) const` with R = T
/// or std::array<T, K>; the engine minimises F (or min_k F_k).
template <int D, typename F>
EngineResult<D> minimize(const F& fn, const BoxDomain<D>& dom, const EngineOptions& opt) {
  using ADI = AD<D, Interval>;
  using AD2 = Eigen::AutoDiffScalar<Eigen::Matrix<ADI, D, 1>>;  // second derivatives
  constexpr std::size_t K =
      std::tuple_size_v<std::decay_t<decltype(components(fn(std::array<Interval, D>{})))>>;
  struct Node {
    Cell<D> cell;
    double lower;
    int split;
  };
  struct Greater {
    bool operator()(const Node& a, const Node& b) const {
      if (a.lower != b.lower) return a.lower > b.lower;
      for (int d = 0; d < D; ++d)
        if (a.cell.level[d] != b.cell.level[d]) return a.cell.level[d] > b.cell.level[d];
      for (int d = 0; d < D; ++d)
        if (a.cell.index[d] != b.cell.index[d]) return a.cell.index[d] > b.cell.index[d];
      return false;
    }
  };
  EngineResult<D> res;
  const auto t0 = std::chrono::steady_clock::now();

  // What one box evaluation learns: the node, and the rigorous values of min_k F_k at the
  // points it evaluated (merged into U in a fixed order, so parallel evaluation stays
  // deterministic).
  struct PointRec {
    std::array<double, D> q;
    double lo, up;
  };
  struct Out {
    Node node;
    std::array<PointRec, 2 * K> pts;
    int npts = 0;
  };
  auto point_value = [&](const std::array<double, D>& q, Out& out) {
    std::array<Interval, D> qi;
    for (int d = 0; d < D; ++d) qi[d] = Interval(q[d]);
    const auto fq = components(fn(qi));
    // min_k F_k(q) ∈ [min_k lo_k, min_k up_k].
    double lo = fq[0].lower(), up = fq[0].upper();
    for (std::size_t k = 1; k < K; ++k)
      lo = std::min(lo, fq[k].lower()), up = std::min(up, fq[k].upper());
    out.pts[out.npts++] = PointRec{q, lo, up};
    return fq;
  };
  auto merge = [&](const Out& out) {
    // The heap's order (Greater) and U need ordered doubles; the interval layer never gives a
    // NaN bound (interval.hpp, IntervalChecking), so one here is a bug, not a result.
    if (std::isnan(out.node.lower))
      throw std::logic_error("branch and bound: a NaN lower bound from the interval layer");
    for (int i = 0; i < out.npts; ++i) {
      if (std::isnan(out.pts[i].lo) || std::isnan(out.pts[i].up))
        throw std::logic_error("branch and bound: a NaN point value from the interval layer");
      const PointRec& r = out.pts[i];
      if (r.up < res.U) res.U = r.up, res.u_point = r.q;
      if (r.lo > res.max_point_lower) res.max_point_lower = r.lo, res.max_point = r.q;
    }
    ++res.boxes;
  };

  auto evaluate = [&](const Cell<D>& c, double target) -> Out {
    // Upward rounding for the whole evaluation, so its interval operations need no mode
    // switch (interval.hpp). The doubles computed here (centres, split choices) are
    // heuristics whose rounding does not matter; every bound is an Interval.
    const UpwardRoundingScope upward;
    Out out;
    std::array<Interval, D> x;
    std::array<ADI, D> xa;
    std::array<double, D> m;
    for (int d = 0; d < D; ++d) {
      x[d] = dom.extent(c, d);
      m[d] = median(x[d]);
      xa[d] = ad_variable<D, Interval>(x[d], d);
    }
    int split = 0;
    if (opt.form == Form::kNatural) {
      const auto v = components(fn(x));
      double lower = v[0].lower();
      for (std::size_t k = 1; k < K; ++k) lower = std::min(lower, v[k].lower());
      point_value(m, out);
      double best = -1;
      for (int d = 0; d < D; ++d)
        if (width(x[d]) > best) best = width(x[d]), split = d;
      out.node = Node{c, lower, split};
      return out;
    }
    // Values: natural extensions F_k(X); derivatives: ∇F_k(X).
    const auto fa_all = components(fn(xa));
    std::array<double, K> lo_k;
    std::array<int, K> split_k;
    // One centre for all components (one rigorous point evaluation gives every F_k(c)):
    // Baumann's for the component whose natural bound is lowest, the one that decides.
    std::size_t kc = 0;
    for (std::size_t k = 1; k < K; ++k)
      if (fa_all[k].value().lower() < fa_all[kc].value().lower()) kc = k;
    // Mean-value form F(c) + ∇F(X)·(X − c). kMeanValue centres it at the midpoint; kBest at
    // Baumann's centre c_d = (g⁺ lo − g⁻ hi)/(g⁺ − g⁻), which maximises the lower bound and
    // is the low (high) end of the box where F is certainly increasing (decreasing) in x_d,
    // so a minimum on the boundary of the domain converges quadratically too.
    std::array<double, D> ctr = m;
    if (opt.form != Form::kMeanValue) {
      for (int d = 0; d < D; ++d) {
        const Interval& g = fa_all[kc].derivatives()(d);
        const double lo = x[d].lower(), hi = x[d].upper();
        if (g.lower() >= 0) {
          ctr[d] = lo;
        } else if (g.upper() <= 0) {
          ctr[d] = hi;
        } else {
          const double cd = (g.upper() * lo - g.lower() * hi) / (g.upper() - g.lower());
          ctr[d] = std::isfinite(cd) ? std::clamp(cd, lo, hi) : m[d];
        }
      }
    }
    const auto f_ctr = point_value(ctr, out);
    for (std::size_t k = 0; k < K; ++k) {
      const ADI& fa = fa_all[k];
      Interval mv = f_ctr[k];
      double best = -1;
      bool finite = true;
      int sp = 0;
      for (int d = 0; d < D; ++d) {
        const Interval term = fa.derivatives()(d) * (x[d] - Interval(ctr[d]));
        mv += term;
        // Split where the mean-value form loses most: |∂F/∂x_d| · width_d.
        finite = finite && std::isfinite(width(term));
        if (width(term) > best) best = width(term), sp = d;
      }
      if (!finite) {  // an unbounded derivative: split the relatively widest dimension
        best = -1;
        for (int d = 0; d < D; ++d) {
          const double rel = width(x[d]) / std::max(width(dom.axis[d].hi - dom.axis[d].lo), 1e-300);
          if (rel > best) best = rel, sp = d;
        }
      }
      lo_k[k] = mv.lower();
      if (opt.form != Form::kMeanValue) lo_k[k] = std::max(lo_k[k], fa.value().lower());
      split_k[k] = sp;
    }

    if (opt.form == Form::kTaylor2) {
      // Second-order Taylor form, for each component not yet at the target. Where ∂F/∂x_d
      // has a certain sign on X, min_X F lies on the face x_d = lo_d (or hi_d): collapse that
      // dimension to the face (sound: F is monotone there). On the reduced box X', with c its
      // midpoint:
      //   F(X') ⊆ F(c) + ∇F(c)·(X' − c) + ½ (X' − c)ᵀ ∇²F(X) (X' − c),
      // with F(c), ∇F(c) rigorous at the point and ∇²F(X) from nested autodiff over the box.
      std::array<AD2, D> x2;
      for (int d = 0; d < D; ++d) {
        Eigen::Matrix<ADI, D, 1> der;
        for (int k = 0; k < D; ++k) der(k) = ad_constant<D, Interval>(Interval(k == d ? 1.0 : 0.0));
        x2[d] = AD2(ad_variable<D, Interval>(x[d], d), der);
      }
      std::optional<std::decay_t<decltype(components(fn(x2)))>> f2_all;
      for (std::size_t k = 0; k < K; ++k) {
        if (lo_k[k] >= target) continue;
        if (!f2_all) f2_all = components(fn(x2));
        const AD2& f2 = (*f2_all)[k];
        const ADI& fa = fa_all[k];
        std::array<Interval, D> xr = x;
        std::array<double, D> cr;
        for (int d = 0; d < D; ++d) {
          const Interval& g = fa.derivatives()(d);
          if (g.lower() >= 0)
            xr[d] = Interval(x[d].lower());
          else if (g.upper() <= 0)
            xr[d] = Interval(x[d].upper());
          cr[d] = median(xr[d]);
        }
        std::array<ADI, D> ca;
        for (int d = 0; d < D; ++d) ca[d] = ad_variable<D, Interval>(Interval(cr[d]), d);
        const ADI fc = components(fn(ca))[k];
        point_value(cr, out);
        Interval t2 = fc.value();
        std::array<Interval, D> dx;
        for (int d = 0; d < D; ++d) {
          dx[d] = xr[d] - Interval(cr[d]);
          t2 += fc.derivatives()(d) * dx[d];
        }
        double best2 = -1;
        int split2 = split_k[k];
        for (int i = 0; i < D; ++i) {
          const Interval hii = f2.derivatives()(i).derivatives()(i);
          Interval row = Interval(0.5) * hii * sqr(dx[i]);
          for (int j = i + 1; j < D; ++j)
            row += f2.derivatives()(i).derivatives()(j) * dx[i] * dx[j];
          t2 += row;
          // Split the dimension whose Hessian row loses most (by width of x_i's terms).
          const double wi = width(f2.derivatives()(i).derivatives()(i)) * width(x[i]) * width(x[i]);
          if (wi > best2) best2 = wi, split2 = i;
        }
        if (t2.lower() > lo_k[k]) lo_k[k] = t2.lower(), split_k[k] = split2;
      }
    }
    // The box's bound on min_k F_k; split where the weakest component loses most.
    std::size_t kmin = 0;
    for (std::size_t k = 1; k < K; ++k)
      if (lo_k[k] < lo_k[kmin]) kmin = k;
    out.node = Node{c, lo_k[kmin], split_k[kmin]};
    return out;
  };

  std::priority_queue<Node, std::vector<Node>, Greater> heap;
  std::array<int, D> lv;
  for (int d = 0; d < D; ++d)
    lv[d] = d < int(opt.init_levels.size()) ? opt.init_levels[d] : opt.init_level;
  std::uint64_t n_init = 1;
  for (int d = 0; d < D; ++d) n_init <<= lv[d];
  std::vector<Cell<D>> cells(n_init);
  for (std::uint64_t k = 0; k < n_init; ++k) {
    std::uint64_t r = k;
    for (int d = D - 1; d >= 0; --d) {
      cells[k].level[d] = std::uint8_t(lv[d]);
      cells[k].index[d] = std::uint32_t(r & ((1u << lv[d]) - 1));
      r >>= lv[d];
    }
  }
  std::vector<Out> outs;
  auto evaluate_all = [&](const std::vector<Cell<D>>& cs, double target) {
    outs.assign(cs.size(), Out{});
    tbb::parallel_for(std::size_t(0), cs.size(),
                      [&](std::size_t i) { outs[i] = evaluate(cs[i], target); });
  };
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
    if (opt.stop_when_negative && res.U < 0) {
      res.stop = Stop::kNegative;
      break;
    }
    target = res.U - opt.tolerance * std::fabs(res.U);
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
      if (n.cell.level[n.split] >= kMaxLevel) {
        // This dimension cannot be refined: split the least refined one that can.
        int d2 = -1;
        for (int d = 0; d < D; ++d)
          if (n.cell.level[d] < kMaxLevel && (d2 < 0 || n.cell.level[d] < n.cell.level[d2])) d2 = d;
        if (d2 < 0) {
          stuck.push_back(n);
          continue;
        }
        n.split = d2;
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
  res.L = heap.empty() ? std::numeric_limits<double>::infinity() : heap.top().lower;
  res.leaves.reserve(heap.size() + stuck.size());
  for (const Node& n : stuck) {
    res.L = std::min(res.L, n.lower);
    if (n.lower < target) ++res.depth_limited;
    res.leaves.push_back(Leaf<D>{n.cell, n.lower});
  }
  while (!heap.empty()) {
    res.leaves.push_back(Leaf<D>{heap.top().cell, heap.top().lower});
    heap.pop();
  }
  return res;
}

}  // namespace skateproof::certify
