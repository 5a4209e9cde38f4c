#pragma once
/// The TOML pieces of a scenario file that other inputs (campaigns,
/// src/skateproof/sim/campaign/campaign.hpp) share, so that the controller tables are parsed and
/// validated in one place.
#include <string>
#include <toml++/toml.h>

#include "skateproof/control/config.hpp"
#include "skateproof/model/params.hpp"

namespace skateproof {

/// `rel` resolved against the folder of `file` (absolute paths unchanged).
std::string resolve_path(const std::string& file, const std::string& rel);

/// Parses the [control], [switching] and [filters] tables of `root` (keys of
/// data/scenarios/*.toml) into c; throws InputError `FILE: KEY: problem`.
void parse_controller(const std::string& path, const toml::table& root, ControlConfig& c);

/// Copies the plant constants and ε1..ε6 of a parameter set into the controller's config.
void apply_params(const Params& p, ControlConfig& c);

}  // namespace skateproof
