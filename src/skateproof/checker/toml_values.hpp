#pragma once
/// The checker's readers' shared rules for a TOML value (param_values.cpp,
/// reference_values.cpp): problems as ParamsFileError "FILE: KEY: problem", numbers as
/// binary64 (an integer converts to the nearest double, as a float literal does), never NaN or
/// infinite.
#include <toml++/toml.h>

#include <cmath>
#include <string>

#include "skateproof/checker/param_values.hpp"

namespace skateproof::checker::values {

[[noreturn]] inline void fail(const std::string& file, const std::string& key,
                              const std::string& what) {
  throw ParamsFileError(file + ": " + key + ": " + what);
}

inline double real(const std::string& file, const std::string& key, const toml::node* n) {
  if (!n) fail(file, key, "missing key");
  double x = 0;
  if (const auto* f = n->as_floating_point())
    x = f->get();
  else if (const auto* i = n->as_integer())
    x = static_cast<double>(i->get());
  else
    fail(file, key, "expected a number");
  if (!std::isfinite(x)) fail(file, key, "must be finite");
  return x;
}

}  // namespace skateproof::checker::values
