// The regular paver (bnb/paver.hpp) on a disc: x² + y² ≤ r² on [−1, 1]², decided by interval
// evaluation over each cell (certainly inside: yes; certainly outside: no; else unknown).
#include "skateproof/bnb/paver.hpp"

#include <tbb/global_control.h>

#include <catch2/catch.hpp>

#include <atomic>
#include <numbers>

using namespace skateproof;
using namespace skateproof::bnb;

namespace {

constexpr double kR = 0.7;
const BoxDomain<2> kDom{{Axis{Interval(-1.0), Interval(1.0)}, Axis{Interval(-1.0), Interval(1.0)}}};

Decision disc(int depth, const CellIndex<2>& id) {
  const auto x = paving_box<2>(kDom, depth, id);
  const Interval q = sqr(x[0]) + sqr(x[1]);
  const Interval r2 = sqr(Interval(kR));
  if (cerle(q, r2)) return Decision::kYes;
  if (cergt(q, r2)) return Decision::kNo;
  return Decision::kUnknown;
}

Paving<2, Decision> pave_disc(int max_depth) {
  return pave<2, Decision>({2, max_depth}, parallel_round<2, Decision>(disc),
                           [](Decision d) { return d; });
}

// Areas of the yes, no and unknown cells (exact: dyadic squares of [−1, 1]²).
std::array<double, 3> areas(const Paving<2, Decision>& p) {
  std::array<double, 3> a{};
  for (const auto& l : p.leaves) a[int(l.value)] += std::ldexp(4.0, -2 * l.depth);
  return a;
}

}  // namespace

TEST_CASE("paver: the disc's area lies between the yes cells and yes + unknown", "[bnb][paver]") {
  const double area = std::numbers::pi * kR * kR;
  double last_unknown = 5;
  for (int depth : {4, 6, 8}) {
    INFO("max depth " << depth);
    const auto p = pave_disc(depth);
    const auto a = areas(p);
    CHECK(a[0] + a[1] + a[2] == 4.0);  // a paving of the square
    CHECK(a[0] <= area);
    CHECK(area <= a[0] + a[2]);
    CHECK(a[1] <= 4.0 - area);
    // Unknown cells straddle the circle: fewer than its length over the cell side, times 4.
    const double side = std::ldexp(2.0, -depth);
    CHECK(a[2] <= 4 * (2 * std::numbers::pi * kR / side) * side * side);
    CHECK(a[2] < last_unknown);  // deeper is tighter
    last_unknown = a[2];
    for (const auto& l : p.leaves) {
      CHECK(l.depth >= 2);
      CHECK(l.depth <= depth);
      if (l.value == Decision::kUnknown) CHECK(l.depth == depth);  // only unknown is bisected
      if (l.value != Decision::kUnknown) CHECK(disc(l.depth, l.index) == l.value);
    }
  }
}

TEST_CASE("paver: leaves are sorted by position and do not overlap", "[bnb][paver]") {
  const int D = 7;
  const auto p = pave_disc(D);
  std::vector<std::vector<int>> hit(1 << D, std::vector<int>(1 << D, 0));
  std::array<std::uint64_t, 2> prev{};
  bool first = true, sorted = true;
  for (const auto& l : p.leaves) {
    const int sh = D - l.depth;
    const std::array<std::uint64_t, 2> k{std::uint64_t(l.index[0]) << sh, std::uint64_t(l.index[1])
                                                                              << sh};
    sorted = sorted && (first || prev < k);
    prev = k, first = false;
    for (std::uint64_t i = k[0]; i < k[0] + (1u << sh); ++i)
      for (std::uint64_t j = k[1]; j < k[1] + (1u << sh); ++j) ++hit[i][j];
  }
  CHECK(sorted);
  bool once = true;
  for (const auto& row : hit)
    for (int h : row) once = once && h == 1;
  CHECK(once);
  // Tested: every leaf, and every bisected cell (4 children each).
  std::uint64_t internal = (p.leaves.size() - 16) / 3;
  CHECK(p.cells_tested == p.leaves.size() + internal);
}

TEST_CASE("paver: the same paving for 1 and 2 threads and a serial round", "[bnb][paver]") {
  auto leaves = [](const Paving<2, Decision>& p) {
    std::vector<std::tuple<int, std::uint32_t, std::uint32_t, int>> v;
    for (const auto& l : p.leaves) v.emplace_back(l.depth, l.index[0], l.index[1], int(l.value));
    return v;
  };
  auto threads = [&](std::size_t n) {
    const tbb::global_control gc(tbb::global_control::max_allowed_parallelism, n);
    return leaves(pave_disc(8));
  };
  const auto one = threads(1), two = threads(2);
  CHECK(one == two);
  const PaverRound<2, Decision> serial = [](int depth, const std::vector<CellIndex<2>>& cells) {
    std::vector<Decision> out;
    for (const auto& c : cells) out.push_back(disc(depth, c));
    return out;
  };
  CHECK(leaves(pave<2, Decision>({2, 8}, serial, [](Decision d) { return d; })) == one);
}

TEST_CASE("paver: stop keeps the paving a paving; a cancelled round uses skip", "[bnb][paver]") {
  int rounds = 0;
  const PaverRound<2, Decision> counted = [&](int depth, const std::vector<CellIndex<2>>& cells) {
    ++rounds;
    std::vector<Decision> out;
    for (const auto& c : cells) out.push_back(disc(depth, c));
    return out;
  };
  const auto p = pave<2, Decision>(
      {2, 8}, counted, [](Decision d) { return d; }, [&] { return rounds == 2; });
  CHECK(p.stopped);
  CHECK(rounds == 2);
  double a = 0;
  for (const auto& l : p.leaves) {
    a += std::ldexp(4.0, -2 * l.depth);
    CHECK(l.depth <= 3);
  }
  CHECK(a == 4.0);

  std::atomic<bool> cancel{true};
  std::atomic<std::uint64_t> skipped{0};
  ParallelRoundHooks<2, Decision> hooks;
  hooks.cancel = &cancel;
  hooks.skip = [](int, const CellIndex<2>&) { return Decision::kUnknown; };
  hooks.skipped = &skipped;
  const auto q = pave<2, Decision>(
      {2, 8}, parallel_round<2, Decision>(disc, hooks), [](Decision d) { return d; },
      [&] { return cancel.load(); });
  CHECK(q.stopped);
  CHECK(q.leaves.size() == 16);
  CHECK(skipped == 16);
  for (const auto& l : q.leaves) CHECK(l.value == Decision::kUnknown);
}
