#pragma once
/// The controller file (data/controllers/*.toml, docs/controller.md): the gains of (24)/(22)
/// and (33)/(32), the (ε1, ε3, μ) switch and the filters of Sec. V, in the tables [control],
/// [switching] and [filters]. Scenario, campaign and bounds-reference files name one with
/// `controller = "FILE"` (resolved against the naming file's folder), so that the gains they
/// share are written once. Unknown or missing keys, wrong types, non-finite numbers and values
/// out of range are errors `FILE: KEY: problem` (InputError, exit 2).
#include <cstddef>
#include <string>
#include <toml++/toml.h>
#include <vector>

#include "skateproof/control/config.hpp"

namespace skateproof {

/// An array of exactly `size` finite numbers at `key` (KEY[i] names a bad element); shared
/// with the scenario loader's [initial] table.
std::vector<double> number_array(const std::string& file, const std::string& key,
                                 const toml::node& n, std::size_t size);

/// Parses the [control], [switching] and [filters] tables of `root` into c; the plant
/// constants, ε's and τ_max of c are left as they are.
void parse_controller_tables(const std::string& path, const toml::table& root, ControlConfig& c);

/// Loads a controller file: `description` (optional string) and the three tables, nothing
/// else.
void load_controller_file(const std::string& path, ControlConfig& c);

/// The controller of a file `path` that may name a controller file: `controller = "FILE"`
/// (resolved against path's folder; the file's own [control], [switching], [filters] are
/// then an error) or those tables in `path` itself. Returns the resolved controller file, or
/// "" when the tables are inline.
std::string controller_of(const std::string& path, const toml::table& root, ControlConfig& c);

}  // namespace skateproof
