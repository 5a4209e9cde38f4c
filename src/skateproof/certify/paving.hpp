#pragma once
/// `skateproof map`: a certified paving of a 2-D slice of (ε1..ε4) space into
/// transverse, not transverse and undecided cells (format: data/maps/README.md).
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

#include "skateproof/model/params.hpp"

namespace skateproof::certify {

/// One axis of the slice: ε_num, or the ratio ε_num/ε_den with ε_den fixed.
struct SliceAxis {
  std::string name;  // as written: "eps3/eps1" or "eps4"
  int num = 0;       // 1..4: the ε the axis sets
  int den = 0;       // 0 for a plain ε, else 1..4: the fixed ε it divides
  double lo = 0, hi = 0;
};

struct Slice {
  std::string source;
  SliceAxis x, y;
  std::array<double, 4> eps{};  // ε1..ε4; the entries the axes set are unused (0)
  std::vector<int> mu;          // for det_lower only (N does not depend on μ)
  bool sign_switch = false;     // for det_lower only (N(−ε1, −ε3; α) = N(ε1, ε3; −α))
  Domain domain;                // η̄_r range, for det_lower only
  std::optional<std::array<double, 2>> mark;  // a point to mark on the plot
  std::string mark_label = "marked point";
  int initial_depth = 3;            // the slice starts as 2^d × 2^d cells
  int max_depth = 7;                // cells are split no deeper than this
  std::uint64_t max_boxes = 20000;  // budget of the 4-D branch and bound, per cell
};

/// Reads SLICE.toml; throws InputError (`FILE: KEY: problem`) on any problem.
Slice load_slice(const std::string& path);
Slice parse_slice(const std::string& text, const std::string& name);

enum class CellStatus { kTransverse, kNotTransverse, kUndecided };
const char* to_string(CellStatus s);

/// Cell (depth, ix, iy): x ∈ x.lo + (x.hi − x.lo)·[ix, ix + 1]/2^depth, likewise y; the proofs
/// cover an outward-rounded enclosure of it.
struct MapCell {
  int depth = 0;
  std::uint32_t ix = 0, iy = 0;
  double x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;  // nearest doubles of the cell's corners
  CellStatus status = CellStatus::kUndecided;
  int sign = 0;       // transverse: the sign of N (and of det H̄_g)
  double margin = 0;  // transverse: proven |N(α; ε)| ≥ margin on T² × cell
  double det_lower = 0;  // transverse: proven |det H̄_g| ≥ det_lower on T² × η̄ × μ × signs × cell
  std::array<double, 2> alpha_pos{}, alpha_neg{};  // not transverse: α⁺, α⁻
  std::uint64_t boxes = 0;                         // 4-D boxes evaluated for this cell
  bool by_theorem = false;   // the status follows from Theorem transverse_iff_region
  bool bnb_decided = false;  // the branch and bound decided too (margin or witnesses proven)
};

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

/// The adaptive paving: all cells of `initial_depth`, then every undecided cell split in four
/// until `max_depth`, one round per depth. `classify` does a round: by default the cells are
/// classified in parallel (oneTBB); the MPI ranks of cli/distributed.hpp are another. Either
/// way the result does not depend on the thread or rank count. Throws std::runtime_error if
/// directed rounding fails.
MapResult build_map(const Slice& s, const ClassifyLevel& classify = {}, const MapHooks& hooks = {});

/// CSV: `# ` header lines, then x_lo,x_hi,y_lo,y_hi,status,depth,sign,margin_N,det_lower,
/// boxes,a1_pos,a2_pos,a1_neg,a2_neg (empty fields where they do not apply). Numbers %.17g
/// (corners) and %.9g, so the file is reproducible byte for byte.
std::string map_csv(const MapResult& m, const std::vector<std::string>& header);

/// Segments (x0, y0, x1, y1) of the boundary of the region where condition (38) holds,
/// by marching squares on an n × n grid of the slice, crossings located by bisection.
std::vector<std::array<double, 4>> condition_38_boundary(const Slice& s, int n);

/// A self-contained gnuplot script (data inline) drawing the paving, the boundary of (38) and
/// the mark, to `png` (terminal `png_terminal`: "pngcairo" or "png") and `svg`.
std::string map_gnuplot(const Slice& s, const MapResult& m, const std::string& png,
                        const std::string& png_terminal, const std::string& svg,
                        const std::string& title);

}  // namespace skateproof::certify
