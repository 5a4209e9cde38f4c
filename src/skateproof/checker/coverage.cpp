#include "skateproof/checker/coverage.hpp"

#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <utility>

// CGAL ships sentinels for int only; cells scaled to 2^32 need 64-bit coordinates.
namespace CGAL::Box_intersection_d {
template <>
struct box_limits<std::int64_t> {
  static std::int64_t inf() { return std::numeric_limits<std::int64_t>::min(); }
  static std::int64_t sup() { return std::numeric_limits<std::int64_t>::max(); }
};
}  // namespace CGAL::Box_intersection_d

namespace skateproof::checker {
namespace {

__extension__ typedef unsigned __int128 u128;  // exact measure: up to 2^96 per case

using IBox = CGAL::Box_intersection_d::Box_with_info_d<std::int64_t, 3, std::size_t>;

std::int64_t lower_corner(const Cell& c, int d) {
  return static_cast<std::int64_t>(c.index[d] << (kMaxLevel - c.level[d]));
}

}  // namespace

std::string describe(const Cell& c, std::size_t i) {
  return "box " + std::to_string(i) + " (line " + std::to_string(c.line) + ": " +
         std::to_string(c.level[0]) + " " + std::to_string(c.level[1]) + " " +
         std::to_string(c.level[2]) + " " + std::to_string(c.index[0]) + " " +
         std::to_string(c.index[1]) + " " + std::to_string(c.index[2]) + ")";
}

std::optional<std::string> coverage_failure(const std::vector<Cell>& cells) {
  if (cells.empty()) return "coverage: no boxes";
  for (std::size_t i = 0; i < cells.size(); ++i)
    for (int d = 0; d < 3; ++d)
      if (cells[i].index[d] >= (std::uint64_t{1} << cells[i].level[d]))
        return describe(cells[i], i) + ": coverage: index " + std::to_string(cells[i].index[d]) +
               " >= 2^" + std::to_string(cells[i].level[d]) + " in dimension " +
               std::to_string(d + 1) + " (outside the domain)";

  // Overlaps: half-open boxes [lo, hi), so cells that only touch do not intersect.
  std::vector<IBox> boxes;
  boxes.reserve(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    std::int64_t lo[3], hi[3];
    for (int d = 0; d < 3; ++d) {
      lo[d] = lower_corner(cells[i], d);
      hi[d] = lo[d] + (std::int64_t{1} << (kMaxLevel - cells[i].level[d]));
    }
    boxes.emplace_back(lo, hi, i);
  }
  std::optional<std::pair<std::size_t, std::size_t>> first;
  auto report = [&](const IBox& a, const IBox& b) {
    std::pair<std::size_t, std::size_t> p = std::minmax(a.info(), b.info());
    if (!first || p < *first) first = p;
  };
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), report, std::ptrdiff_t(10),
                                CGAL::Box_intersection_d::HALF_OPEN);
  if (first)
    return describe(cells[first->first], first->first) + " and " +
           describe(cells[first->second], first->second) + ": coverage: interiors overlap";

  // Disjoint closed grid cells inside the domain whose measures add up to the domain's
  // measure cover it: exact sum in units of the 2^-32-grid, domain = 2^96.
  u128 total = 0;
  for (const Cell& c : cells)
    total += u128{1} << (3 * kMaxLevel - c.level[0] - c.level[1] - c.level[2]);
  const u128 full = u128{1} << (3 * kMaxLevel);
  if (total != full) {
    // Disjoint cells inside the domain cannot exceed it; report the gap as a fraction.
    const double frac = static_cast<double>(full - total) / static_cast<double>(full);
    return "coverage: the boxes leave a gap of " + hex_double(frac) +
           " of the domain's measure (exact integer sum differs)";
  }
  return std::nullopt;
}

std::optional<std::string> order_failure(const std::vector<Cell>& cells) {
  for (std::size_t i = 1; i < cells.size(); ++i) {
    const auto key = [&](const Cell& c) {
      return std::array<std::int64_t, 3>{lower_corner(c, 0), lower_corner(c, 1),
                                         lower_corner(c, 2)};
    };
    if (!(key(cells[i - 1]) < key(cells[i])))
      return describe(cells[i], i) + ": order: not after " + describe(cells[i - 1], i - 1) +
             " in the canonical order (lower corners lexicographic in alpha1, alpha2, eta_bar)";
  }
  return std::nullopt;
}

}  // namespace skateproof::checker
