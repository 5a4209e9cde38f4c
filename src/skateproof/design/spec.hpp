#pragma once
/// The design spec (docs/design.md, data/design/*.toml): the plant, the bounds reference (class
/// and step-1 gains), the range or fixed value of each ε1..ε6, the constraints and the search
/// settings of `skateproof design`. Problems are InputError lines `FILE: KEY: problem`.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "skateproof/control/bounds_file.hpp"
#include "skateproof/model/params.hpp"

namespace skateproof::design {

/// A fixed value (lo == hi, nonzero) or a searched range 0 < lo < hi.
struct Range {
  double lo = 0, hi = 0;
  bool searched() const { return hi > lo; }
};

/// The two objectives the search knows (docs/design.md: a control-effort bound is not derived).
struct Objectives {
  bool limsup_g = true;  // minimise the proven limsup |g~|
  bool margin = true;    // maximise the certified margin L = min |det H_g_bar|
};

struct Constraints {
  double min_margin = 0;             // L >= this
  double rho = 0.9;                  // kappa |eps5| <= rho < 1
  std::optional<double> max_inv_Hg;  // sup ||H_g_bar^-1|| <= this
  double min_det_Hxi = 0;            // |eps5 eps6| / 2 >= this
};

struct SearchSettings {
  int grid = 3;         // points per searched axis of eps1..eps4 in round 0
  int rounds = 2;       // refinement rounds, each halving the step around the front
  int eps5_steps = 24;  // eps5 values tried per candidate (then as many again near the best)
  std::uint64_t max_boxes = 400'000;          // bounds: per case and supremum
  std::uint64_t certify_max_boxes = 200'000;  // certify: per case
};

struct Spec {
  std::string source, description;
  /// Plant, mu, sign_switch and domain of every candidate; its eps are the ranges' lower ends.
  model::Params base;
  std::string bounds_path;  // resolved against the spec's folder
  bounds::BoundsInput bounds;
  std::array<Range, 6> eps;
  Objectives objectives;
  Constraints constraints;
  SearchSettings search;
  /// Parameter files marked on the plot for comparison (resolved), e.g. the shipped sets.
  std::vector<std::string> compare;
};

/// Loads a spec and its bounds reference; throws InputError (`FILE: KEY: problem`).
Spec load_spec(const std::string& path);
/// The same on TOML text, named `path` in messages (the bounds reference is still read).
Spec parse_spec(const std::string& text, const std::string& path);

}  // namespace skateproof::design
