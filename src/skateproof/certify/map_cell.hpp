#pragma once
/// A cell of the certified map (paving.hpp): what is proven about it, and its wire format
/// between the ranks of one MPI job (cli/distributed.hpp).
#include <array>
#include <cstdint>
#include <string>

namespace skateproof::certify {

/// What is proven of every parameter of a cell (paving.hpp).
enum class CellStatus { kTransverse, kNotTransverse, kUndecided };
/// "transverse", "not_transverse", "undecided" (the map CSV's spelling).
const char* to_string(CellStatus s);

/// Cell (depth, ix, iy): x ∈ x.lo + (x.hi − x.lo)·[ix, ix + 1]/2^depth, likewise y; the proofs
/// cover an outward-rounded enclosure of it.
struct MapCell {
  int depth = 0;
  std::uint32_t ix = 0, iy = 0;
  double x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;  ///< nearest doubles of the cell's corners
  CellStatus status = CellStatus::kUndecided;
  int sign = 0;       ///< transverse: the sign of N (and of det H̄_g)
  double margin = 0;  ///< transverse: proven |N(α; ε)| ≥ margin on T² × cell
  double det_lower = 0;  ///< transverse: proven |det H̄_g| ≥ det_lower on T² × η̄ × μ × signs × cell
  std::array<double, 2> alpha_pos{}, alpha_neg{};  ///< not transverse: α⁺, α⁻
  std::uint64_t boxes = 0;                         ///< 4-D boxes evaluated for this cell
  bool by_theorem = false;   ///< the status follows from Theorem transverse_iff_region
  bool bnb_decided = false;  ///< the branch and bound decided too (margin or witnesses proven)
};

/// One line of words, doubles as their exact bits (ranks of one job run the same build).
std::string encode_cell(const MapCell& c);
/// The inverse of encode_cell; throws std::logic_error on a malformed message.
MapCell decode_cell(const std::string& s);

}  // namespace skateproof::certify
