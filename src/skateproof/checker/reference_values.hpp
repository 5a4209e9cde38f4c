#pragma once
/// The checker's own reading of a bounds reference (data/bounds/*.toml, docs/formats-inputs.md)
/// and of the controller file it names: the question a certificate's Appendix records must be
/// about (reader.hpp, Question). Written from the format's documentation, not from the
/// certifier's reader (control/bounds_file.cpp); the conventions it must share are the
/// format's own: a class bound and ε_g are the double one ulp above their decimal text, u_r3_max
/// defaults to u_r_max, a gain matrix is 3 numbers (diagonal) or 3 rows, and (22) has W_g = I,
/// ε_g = 0.
#include <string>

#include "skateproof/checker/reader.hpp"

namespace skateproof::checker {

/// Reads PATH (and its `controller = "FILE"`, relative to PATH's folder); throws
/// ParamsFileError ("FILE: KEY: problem", param_values.hpp) when it cannot.
Question read_reference_values(const std::string& path);

}  // namespace skateproof::checker
