// Exact coverage and canonical order of dyadic cells (checker/coverage.hpp).
#include <catch2/catch.hpp>

#include "skateproof/checker/coverage.hpp"

namespace {

using skateproof::checker::Cell;

Cell cell(unsigned l1, unsigned l2, unsigned l3, std::uint64_t k1, std::uint64_t k2,
          std::uint64_t k3) {
  Cell c;
  c.level = {l1, l2, l3};
  c.index = {k1, k2, k3};
  c.bound = 1;
  return c;
}

// The 2^(l1+l2+l3) cells of a uniform grid, in the canonical order.
std::vector<Cell> grid(unsigned l1, unsigned l2, unsigned l3) {
  std::vector<Cell> v;
  for (std::uint64_t i = 0; i < (1u << l1); ++i)
    for (std::uint64_t j = 0; j < (1u << l2); ++j)
      for (std::uint64_t k = 0; k < (1u << l3); ++k) v.push_back(cell(l1, l2, l3, i, j, k));
  return v;
}

}  // namespace

TEST_CASE("coverage: exact partitions are accepted", "[checker]") {
  using skateproof::checker::coverage_failure;
  using skateproof::checker::order_failure;
  CHECK_FALSE(coverage_failure({cell(0, 0, 0, 0, 0, 0)}));
  CHECK_FALSE(coverage_failure(grid(2, 3, 1)));
  CHECK_FALSE(order_failure(grid(2, 3, 1)));
  // Mixed levels: a binary ladder along α1 down to level 32.
  std::vector<Cell> v;
  // [0, 1/2), [1/2, 3/4), [3/4, 7/8), ..., and the last two cells of level 32.
  for (unsigned l = 1; l <= 32; ++l) v.push_back(cell(l, 0, 0, (std::uint64_t{1} << l) - 2, 0, 0));
  v.push_back(cell(32, 0, 0, (std::uint64_t{1} << 32) - 1, 0, 0));
  CHECK_FALSE(coverage_failure(v));
  CHECK_FALSE(order_failure(v));
}

TEST_CASE("coverage: gaps, overlaps and out-of-range cells are rejected", "[checker]") {
  using skateproof::checker::coverage_failure;
  auto g = grid(2, 2, 2);
  auto e = g;
  e.pop_back();
  REQUIRE(coverage_failure(e));
  CHECK_THAT(*coverage_failure(e), Catch::Contains("gap"));
  e = g;
  e.push_back(e[5]);
  REQUIRE(coverage_failure(e));
  CHECK_THAT(*coverage_failure(e), Catch::Contains("overlap"));
  // A finer cell inside a coarser one, with the total measure repaired by dropping another:
  // the measure alone would pass, the overlap test must not.
  e = g;
  e[0] = cell(3, 2, 2, 0, 0, 0);  // inside old cell 0 (half of it)
  e.push_back(cell(3, 2, 2, 1, 0, 0));
  e[1] = cell(3, 2, 2, 0, 0, 1);        // inside cell 1, which lost its other half...
  e.push_back(cell(3, 2, 2, 0, 0, 1));  // ...and a duplicate instead
  REQUIRE(coverage_failure(e));
  CHECK_THAT(*coverage_failure(e), Catch::Contains("overlap"));
  e = g;
  e[3].index[2] = 4;  // k = 2^level
  REQUIRE(coverage_failure(e));
  CHECK_THAT(*coverage_failure(e), Catch::Contains("outside the domain"));
  CHECK(coverage_failure({}));
  // Touching cells are not overlaps (half-open boxes).
  CHECK_FALSE(coverage_failure({cell(1, 0, 0, 0, 0, 0), cell(1, 0, 0, 1, 0, 0)}));
}

TEST_CASE("coverage: order is lexicographic in the lower corners", "[checker]") {
  using skateproof::checker::order_failure;
  auto g = grid(1, 1, 1);
  std::swap(g[2], g[5]);
  REQUIRE(order_failure(g));
  CHECK_THAT(*order_failure(g), Catch::Contains("order"));
  // Different levels compare by the exact corner: 1/2 (level 1) after 1/4 (level 2).
  CHECK_FALSE(order_failure({cell(2, 0, 0, 1, 0, 0), cell(1, 0, 0, 1, 0, 0)}));
  CHECK(order_failure({cell(1, 0, 0, 1, 0, 0), cell(2, 0, 0, 1, 0, 0)}));
}
