#pragma once
/// `skateproof map`: a certified paving of a 2-D slice of (ε1..ε4) space (slice.hpp) into
/// transverse, not transverse and undecided cells (map_cell.hpp), on the regular paver of
/// bnb/paver.hpp. The slice file and the map's files: cli/slice_file.hpp, cli/map_output.hpp.
///
/// What a cell's status means (each a theorem about every parameter in the cell, not about
/// samples): det H̄_g = N(α)/(1 + w²)^{3/2} (first_subsystem.hpp, proven in Coq), so
///  - transverse: N(α; ε) has one sign for all α ∈ T² and all ε in the cell, proven by a
///    4-D (α1, α2, x, y) interval branch and bound on N; hence det H̄_g ≠ 0 for every η̄_r,
///    μ and sign of (ε1, ε3) (the sign switch maps N(α) to N(−α));
///  - not transverse: two points α⁺, α⁻ with N(α⁺; ε) > 0 > N(α⁻; ε) for every ε in the cell,
///    proven by interval evaluation of N over the cell (4 × 4 sub-boxes) at each point;
///  - undecided: neither, at the maximum depth (the boundary runs through these cells).
/// Each cell is also decided, where the interval evaluation is decisive over the cell's ε box, by
/// Theorem transverse_iff_region (proofs/theorems/Region.v; certify/region.hpp); the branch and
/// bound supplies the margin and the witnesses, and a cell where the two disagree is an error.
#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "skateproof/certify/map_cell.hpp"
#include "skateproof/certify/slice.hpp"

namespace skateproof::certify {

/// The enclosures of a cell's x and y extents (outward-rounded hulls of the exact cell).
std::array<double, 4> cell_bounds(const Slice& s, int depth, std::uint32_t ix, std::uint32_t iy);

/// ε1..ε4 at the slice point (x, y) (ratio axes: ε_num = x·ε_den), in double.
std::array<double, 4> slice_eps(const Slice& s, double x, double y);

/// Classifies one cell (deterministic; no seconds budget). Call rounding_self_test() first.
/// The status is the theorem's where it decides the cell, else the branch and bound's; throws
/// std::logic_error if both decide and disagree.
MapCell classify_cell(const Slice& s, int depth, std::uint32_t ix, std::uint32_t iy);
/// The branch and bound alone (witnesses, then the 4-D minimisation of ±N), for comparing the
/// two routes; by_theorem and bnb_decided are left false.
MapCell classify_cell_bnb(const Slice& s, int depth, std::uint32_t ix, std::uint32_t iy);

struct MapResult {
  std::vector<MapCell> leaves;         // the paving, sorted by (x_lo, y_lo)
  std::uint64_t cells_classified = 0;  // leaves and the cells that were split
  std::uint64_t boxes = 0;
  bool interrupted = false;         // cancelled (MapHooks): the refinement stopped early
  std::uint64_t cells_skipped = 0;  // interrupted: cells left undecided without being classified
};

/// What a caller of build_map can watch and stop.
struct MapHooks {
  // After each cell of a round (any thread): the depth, the cells done and in the round.
  std::function<void(int depth, std::size_t done, std::size_t total)> progress;
  // Once set, the default rounds skip their remaining cells, which become undecided leaves of
  // their depth (boxes 0), and no cell is split further: the paving stays a paving.
  const std::atomic<bool>* cancel = nullptr;
};

/// The cells (ix, iy) of one depth, classified (classify_cell) and returned in the same order.
using ClassifyLevel = std::function<std::vector<MapCell>(
    int depth, const std::vector<std::array<std::uint32_t, 2>>& cells)>;

/// The adaptive paving (bnb::pave): all cells of `initial_depth`, then every undecided cell
/// split in four until `max_depth`, one round per depth. `classify` does a round: by default the
/// cells are classified in parallel (oneTBB); the MPI ranks of cli/distributed.hpp are another.
/// Either way the result does not depend on the thread or rank count. Throws std::runtime_error if
/// directed rounding fails.
MapResult build_map(const Slice& s, const ClassifyLevel& classify = {}, const MapHooks& hooks = {});

/// Segments (x0, y0, x1, y1) of the boundary of the region where condition (38) holds,
/// by marching squares on an n × n grid of the slice, crossings located by bisection.
std::vector<std::array<double, 4>> condition_38_boundary(const Slice& s, int n);

}  // namespace skateproof::certify
