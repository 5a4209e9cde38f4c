#pragma once
/// The checker's own reading of a parameter file (DESIGN.md's TOML), with toml++ and nothing
/// from the certifier: the values a certificate must be about. A certificate proves
/// hypothesis 1 of Proposition 4.1 for the values in its `param` lines; binding it to a
/// parameter file means those values equal the file's, bit for bit (the file hash only says
/// whether the text changed).
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace skateproof::checker {

struct ParamValues {
  double m = 0, l = 0, J = 0, Jb = 0;
  std::array<double, 6> eps{};
  std::vector<int> mu;
  bool sign_switch = false;
  double eta_lo = 0, eta_hi = 0;
  double min_margin = 0;  // [gate] min_margin, 0 when absent
};

/// Unreadable or malformed parameter file: bad input (exit 2). what() is "FILE: KEY: problem".
class ParamsFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads the values of PATH as binary64 (a TOML integer converts to the nearest double, as a
/// float literal does). Rejects unknown keys, so that a misspelt key cannot leave a value at
/// its default unseen.
ParamValues read_param_values(const std::string& path);

}  // namespace skateproof::checker
