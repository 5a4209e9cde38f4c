#pragma once
/// The kind of an input file, told from its top-level keys, so that a file of the wrong kind
/// is named as such ("a parameter set, not a scenario") rather than by its first unknown key.
#include <string>

namespace skateproof::cli {

/// The kinds of docs/formats.md, by the anchor of their section there.
enum class FileKind {
  kUnknown,
  kParams,      // parameter-set: [transverse]
  kScenario,    // scenario: params, reference and [initial], no runs
  kCampaign,    // campaign: runs, seed
  kReference,   // reference-chart: [[piece]]
  kController,  // controller: [control]
  kBounds,      // bounds-reference: [reference_class]
  kGrid,        // grid: [grid]
  kSlice,       // slice: [slice]
};

/// The kind of the TOML file `path` by its top-level keys; kUnknown when it cannot be read,
/// is not TOML or matches no kind (the file's own reader then says what is wrong).
FileKind toml_kind(const std::string& path);

/// Throws InputError `PATH: (file): this is a <kind> (docs/formats.md#<anchor>), not a
/// <wanted>` when `path` is recognisably a file of another kind; returns otherwise.
void expect_kind(const std::string& path, FileKind wanted);

}  // namespace skateproof::cli
