#pragma once
/// Whole-file reads and atomic writes: every failure is one InputError `PATH: (file): problem`,
/// and a failed write leaves no half-written file behind.
#include <string>
#include <string_view>

#include "skateproof/io/error.hpp"

namespace skateproof::io {

/// The bytes of a regular file; throws InputError when it is missing, not a regular file, or
/// larger than max_bytes (a limit against inputs that would exhaust memory).
std::string read_file(const std::string& path, std::size_t max_bytes = std::size_t(1) << 30);

/// Writes `text` to `path` atomically: a unique temporary file in the same directory, then
/// rename. The target must be absent or a regular file. Throws InputError on any failure, after
/// removing the temporary file.
void write_file_atomic(const std::string& path, std::string_view text);

/// Checks an output directory before any work starts: creates it (and its parents) when
/// missing, then requires a directory in which a file can really be created (a probe file is
/// made and removed, so /proc/self, a read-only mount or a file in the way are all caught).
/// Throws InputError `DIR: OPTION: problem`.
void prepare_output_dir(const std::string& dir, const std::string& option = "--out");

/// The same for an output prefix (PREFIX.csv, PREFIX.png, ...): its directory is created when
/// missing and must be writable, and PREFIX itself must not be a directory.
void prepare_output_prefix(const std::string& prefix, const std::string& option = "--out");

}  // namespace skateproof::io
