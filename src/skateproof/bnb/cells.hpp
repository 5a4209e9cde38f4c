#pragma once
/// The objects of the branch and bound (search.hpp) and of the paver (paver.hpp): dyadic cells
/// of a box domain, the options, why a search stopped, and its result.
///
/// Boxes are dyadic cells: in dimension d, cell k of level ℓ is
/// lo_d + (hi_d − lo_d)·[k/2^ℓ, (k+1)/2^ℓ], so any partition is an exact integer object
/// (certificates, proofs/FORMAT.md).
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "skateproof/scalar/interval.hpp"

namespace skateproof::bnb {

/// A dyadic cell: per dimension its level and its index at that level.
template <int D>
struct Cell {
  std::array<std::uint8_t, D> level{};
  std::array<std::uint32_t, D> index{};
};

/// One dimension of the domain: [lo, hi] with lo, hi enclosures (e.g. [0, 2π]).
struct Axis {
  Interval lo, hi;
};

/// The domain: a product of axes.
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
/// Hessian is loose; kBest is the default. See bench_certify.) The forms: forms.hpp.
enum class Form { kNatural, kMeanValue, kBest, kTaylor2 };

/// What the search may spend and when it is done.
struct EngineOptions {
  double tolerance = 0.01;  ///< stop when (U − L) ≤ tolerance·|U|
  std::uint64_t max_boxes = 2'000'000;
  double max_seconds = 60;
  Form form = Form::kBest;
  int init_level = 3;               ///< initial uniform split per dimension (unless overridden)
  std::vector<int> init_levels;     ///< per-dimension initial levels (optional)
  bool stop_when_negative = false;  ///< stop as soon as a point with F < 0 is proven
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

/// A cell of the final partition with its proven bound.
template <int D>
struct Leaf {
  Cell<D> cell;
  double lower;  ///< proven: F ≥ lower on the cell
};

/// What a search proved: min F ∈ [L, U], and the partition that shows L.
template <int D>
struct EngineResult {
  double min_lower = -std::numeric_limits<double>::infinity();  ///< proven: min F ≥ min_lower
  double min_upper = std::numeric_limits<double>::infinity();  ///< proven: F(u_point) ≤ min_upper
  std::array<double, D> u_point{};                             ///< where U was found
  double max_point_lower = -std::numeric_limits<double>::infinity();  ///< F(p) ≥ this at p
  std::array<double, D> max_point{};
  Stop stop = Stop::kBoxBudget;
  std::uint64_t boxes = 0;          ///< box evaluations
  std::uint64_t depth_limited = 0;  ///< leaves at kMaxLevel in every dimension, below the target
  std::vector<Leaf<D>> leaves;      ///< the final partition with its proven bounds
};

/// The components of a value of F: F may return one scalar, or std::array<T, K> when the
/// quantity minimised is min_k F_k (each component gets its own enclosure; the box's bound is
/// the smallest of theirs, which is a proven lower bound of min_k F_k).
template <typename T>
std::array<T, 1> components(const T& v) {
  return {v};
}
/// The components of a value of F that is already an array.
template <typename T, std::size_t K>
const std::array<T, K>& components(const std::array<T, K>& v) {
  return v;
}

}  // namespace skateproof::bnb
