#pragma once
/// A 2-D slice of (ε1..ε4) space, the domain of `skateproof map` (paving.hpp). The file that
/// describes one (SLICE.toml, docs/formats.md) is read outside the proof: cli/slice_file.hpp.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "skateproof/model/params.hpp"

namespace skateproof::certify {

/// One axis of the slice: ε_num, or the ratio ε_num/ε_den with ε_den fixed.
struct SliceAxis {
  std::string name;  ///< as written: "eps3/eps1" or "eps4"
  int num = 0;       ///< 1..4: the ε the axis sets
  int den = 0;       ///< 0 for a plain ε, else 1..4: the fixed ε it divides
  double lo = 0, hi = 0;
};

/// The slice: its two axes, the fixed parameters, and how deep the paving goes.
struct Slice {
  std::string source;
  SliceAxis x, y;
  std::array<double, 4> eps{};  ///< ε1..ε4; the entries the axes set are unused (0)
  std::vector<int> mu;          ///< for det_lower only (N does not depend on μ)
  bool sign_switch = false;     ///< for det_lower only (N(−ε1, −ε3; α) = N(ε1, ε3; −α))
  model::Domain domain;         ///< η̄_r range, for det_lower only
  std::optional<std::array<double, 2>> mark;  ///< a point to mark on the plot
  std::string mark_label = "marked point";
  int initial_depth = 3;            ///< the slice starts as 2^d × 2^d cells
  int max_depth = 7;                ///< cells are split no deeper than this
  std::uint64_t max_boxes = 20000;  ///< budget of the 4-D branch and bound, per cell
};

}  // namespace skateproof::certify
