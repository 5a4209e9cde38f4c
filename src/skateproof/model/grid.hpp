#pragma once
/// Parameter grids for `skateproof table` (format: data/grids/README.md).
/// A grid is the Cartesian product of its axes ε1..ε6, μ, η̄-range, expanded in a fixed
/// order (ε1 outermost, η̄ innermost), so set k of a grid is always the same set.
#include <string>
#include <vector>

#include "skateproof/model/params.hpp"

namespace skateproof::model {

/// Reads GRID.toml and expands it; throws InputError (`FILE: KEY: problem`) on any problem.
/// Each set has one μ value (μ is an axis) and source "GRID.toml#k".
std::vector<Params> load_grid(const std::string& path);

/// The same, from TOML text (`name` is used in messages and sources).
std::vector<Params> parse_grid(const std::string& text, const std::string& name);

}  // namespace skateproof::model
