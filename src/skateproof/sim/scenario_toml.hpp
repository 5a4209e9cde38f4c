#pragma once
/// The TOML pieces of a scenario file that other inputs (campaigns,
/// src/skateproof/campaign/campaign.hpp) share, so that the controller tables are parsed and
/// validated in one place.
#include <string>
#include <toml++/toml.h>

#include "skateproof/control/config.hpp"
#include "skateproof/model/params.hpp"

namespace skateproof::sim {

/// `rel` resolved against the folder of `file` (absolute paths unchanged).
std::string resolve_path(const std::string& file, const std::string& rel);

/// The controller of a scenario or campaign file: the controller file it names
/// (`controller = "FILE"`, control/controller_file.hpp) or its own [control], [switching] and
/// [filters] tables; throws InputError `FILE: KEY: problem`. Returns the controller file's
/// resolved path ("" for inline tables).
std::string parse_controller(const std::string& path, const toml::table& root, ControlConfig& c);

/// Copies the plant constants and ε1..ε6 of a parameter set into the controller's config.
void apply_params(const model::Params& p, ControlConfig& c);

}  // namespace skateproof::sim
