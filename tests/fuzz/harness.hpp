#pragma once
/// Shared by every fuzz target (docs/fuzzing.md). A target's .cpp defines
/// LLVMFuzzerTestOneInput; it links either libFuzzer (SKATEPROOF_FUZZ, clang) or replay_main.cpp,
/// which runs files through the same function under CTest in any build.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "skateproof/io/error.hpp"

namespace skateproof::fuzz {

/// The repository's data/ directory.
std::string data_dir();

/// A per-process scratch directory laid out like data/: its params, references, bounds, ...
/// are links to the repository's, so that the relative paths of a fuzzed file
/// (`params = "../params/paper-section5.toml"`) resolve as they do in data/.
const std::string& scratch_dir();

/// Writes the input to scratch_dir()/in/<name> (one file per name, rewritten on each call) and
/// returns its path: the loaders take a path, as the CLI does.
std::string write_input(std::string_view name, const std::uint8_t* data, std::size_t size);

/// Runs f. Bad input may only end in InputError (exit 2); any other exception escapes and is a
/// finding (libFuzzer reports the abort of std::terminate).
template <class F>
void input_errors_only(F&& f) {
  try {
    f();
  } catch (const InputError&) {
  }
}

}  // namespace skateproof::fuzz
