#pragma once
/// The JSON object of `skateproof bounds --json` (docs/formats-outputs.md), from the result of
/// the Appendix bounds (appendix/bounds.hpp): output, so it lives with the program, not in the
/// proof room.
#include <nlohmann/json.hpp>

#include "skateproof/appendix/bounds.hpp"

namespace skateproof::appendix {

/// A supremum object, the one shape of every supremum in `certify --json` and `bounds --json`:
/// {upper, attained, at: {alpha1, alpha2, eta_bar, mu, eps_sign}, boxes, converged}.
nlohmann::json to_json(const Supremum& s);

/// The domain a `suprema` object is over: {alpha: "T^2", eta_bar: [lo, hi]}.
nlohmann::json domain_json(double eta_lo, double eta_hi);

}  // namespace skateproof::appendix

namespace skateproof::bounds {

/// Every supremum with the point where it is attained, the limsups (null when not proven),
/// the small-gain coefficients and the inputs, as `skateproof bounds --json` prints them.
nlohmann::json to_json(const BoundsResult& r, const BoundsInput& in);

}  // namespace skateproof::bounds
