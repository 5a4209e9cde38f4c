#pragma once
/// Exact coverage of the domain by dyadic cells: an integer question (proofs/FORMAT.md).
#include <optional>
#include <string>
#include <vector>

#include "skateproof/checker/reader.hpp"

namespace skateproof::checker {

/// The first coverage failure, or nothing when the cells lie in the domain, are pairwise
/// interior-disjoint (CGAL box_intersection_d, half-open integer boxes) and their total
/// measure equals the domain's (exact 128-bit integers). Cells are scaled to 2^32 per axis.
std::optional<std::string> coverage_failure(const std::vector<Cell>& cells);

/// The first cell not after its predecessor in the canonical order (lower corners
/// lexicographic in α1, α2, η̄), or nothing.
std::optional<std::string> order_failure(const std::vector<Cell>& cells);

/// "box 17 (line 123: 6 6 3 12 40 3)".
std::string describe(const Cell& c, std::size_t i);

}  // namespace skateproof::checker
