#pragma once
/// The parameter set of DESIGN.md (data/params/*.toml): plant, transverse functions, domain.
#include <stdexcept>
#include <string>
#include <vector>

#include "skateproof/io/error.hpp"

namespace skateproof::model {

/// Sec. II: m, l, J, J_b in SI units.
struct PlantParams {
  double m = 0, l = 0, J = 0, Jb = 0;
  bool operator==(const PlantParams&) const = default;
};

/// (37), (39): ε1..ε6; μ values to certify; whether (ε1, ε3) → (−ε1, −ε3) is also certified.
struct TransverseConfig {
  double eps1 = 0, eps2 = 0, eps3 = 0, eps4 = 0, eps5 = 0, eps6 = 0;
  std::vector<int> mu;
  bool sign_switch = false;
  bool operator==(const TransverseConfig&) const = default;
};

/// Where H̄_g must be invertible: α ∈ T², η̄_r ∈ [eta_lo, eta_hi].
struct Domain {
  double eta_lo = 0, eta_hi = 0;
  bool operator==(const Domain&) const = default;
};

struct Params {
  std::string source;  // the file it came from
  PlantParams plant;
  TransverseConfig transverse;
  Domain domain;
  /// Optional [gate] min_margin: check fails when the certified L is below it (0 = none).
  double min_margin = 0;
  /// Optional [gate] appendix = "proven": check also fails when κ|ε5| < 1 (the Appendix's
  /// small-gain regime) is not proven for the bounds reference [gate] reference (a path
  /// relative to the file, resolved here; empty: check's --reference must give one).
  bool gate_appendix_proven = false;
  std::string gate_reference;
  bool operator==(const Params&) const = default;
};

/// Loads and validates a parameter file; throws InputError on any problem.
Params load_params(const std::string& path);
/// The same on TOML text, named `path` in messages and in Params::source (the Python module's
/// dicts: src/skateproof/python/).
Params parse_params(const std::string& text, const std::string& path);

/// Condition (38): |ε3| > (4/3)|ε1| and |ε4| > |ε2| / (2(3/|ε1| − 4/|ε3|)) > 0.
bool condition_38(double eps1, double eps2, double eps3, double eps4);

}  // namespace skateproof::model
