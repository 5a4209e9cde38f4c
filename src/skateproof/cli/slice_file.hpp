#pragma once
/// The slice file of `skateproof map` (SLICE.toml, docs/formats.md) read into certify::Slice.
/// Here, not in certify/: the proof rooms hold no file format (no toml++).
#include <string>

#include "skateproof/certify/slice.hpp"

namespace skateproof::cli {

/// Reads SLICE.toml; throws InputError (`FILE: KEY: problem`) on any problem.
certify::Slice load_slice(const std::string& path);
/// The same on the text of a file named `name` (in messages).
certify::Slice parse_slice(const std::string& text, const std::string& name);

}  // namespace skateproof::cli
