#pragma once
/// JSON conventions of every output: a number that is not finite is null, never 0 or a string.
#include <cmath>
#include <nlohmann/json.hpp>

namespace skateproof::io {

inline nlohmann::ordered_json number_or_null(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}

}  // namespace skateproof::io
