#pragma once
/// The bounds file (data/bounds/*.toml, docs/formats-inputs.md): the stated reference class and
/// the step-1 gains that the Appendix bounds (appendix/bounds.hpp) assume. It sits with the
/// controller file's reader, whose [control] tables it shares (`controller = "FILE"`), so that
/// the proof rooms read no TOML. Problems are InputError lines `FILE: KEY: problem`.
#include <array>
#include <string>

namespace skateproof::bounds {

using Mat3 = std::array<std::array<double, 3>, 3>;

/// The stated reference class (an assumption of the bound, not checked by the tool).
struct ReferenceClass {
  double u_r_max = 0;          // sup_t |u_r(t)|
  double u_r3_max = 0;         // sup_t |u_r3(t)| (≤ u_r_max; defaults to it)
  double eta_bar_max = 0;      // sup_t |η̄(t)|, must lie in the certified domain
  double eta_bar_dot_max = 0;  // sup_t |η̄̇(t)|
};

/// Step-1 control (22) or (24) and its gains.
struct Gains {
  int step1 = 24;
  Mat3 K_g{};
  Mat3 W_g{};        // (24) only
  double eps_g = 0;  // (24) only
};

struct BoundsInput {
  std::string source, description;
  ReferenceClass reference;
  Gains gains;
};

/// Loads a bounds file (data/bounds/*.toml); throws InputError (`FILE: KEY: problem`).
BoundsInput load_bounds_input(const std::string& path);
/// The same on TOML text, named `path` in messages.
BoundsInput parse_bounds_input(const std::string& text, const std::string& path);

}  // namespace skateproof::bounds
