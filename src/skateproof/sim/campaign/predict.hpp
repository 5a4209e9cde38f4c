#pragma once
/// The predicted bounds of a campaign, from the rigorous Appendix code, and what
/// counts as violating them.
#include <array>
#include <string>

#include "skateproof/appendix/bounds.hpp"
#include "skateproof/sim/campaign/run.hpp"
#include "skateproof/sim/campaign/spec.hpp"

namespace skateproof::campaign {

/// Predicted limsups (upper ends) per quantity; +∞ where nothing is predicted.
struct Predicted {
  std::array<double, kQuantities> upper{};
  std::array<bool, kQuantities> claimed{};  // a violation of a claimed bound is exit 1
  std::string regime = "none";              // "proven", "outside" or "none" (no bounds file)
  double factor = 0;                        // ε̄_h/ε_h (lower end), 0 when none
};

/// The mapping from the rigorous bounds to the quantities: (49) always; (50) and
/// |g̃| ≤ |z_g| + sup|f_g| only in the proven regime. Claimed only when `nominal`.
Predicted predicted_from(const bounds::BoundsResult& r, bool nominal);

/// Runs `certify` (constants) and `bounds::compute` for the campaign; regime "none" without
/// a bounds file. Throws InputError when hypothesis 1 is not certified.
Predicted predict(const Campaign& c, int threads = 0);

/// Relative and absolute slack above a predicted bound before an observation counts as a
/// violation: it must dominate the integration error of the tail maxima. bench_campaign
/// measures their change under 100× tighter tolerances: ≤ 2.2e-5 on the Sec. V campaign
/// at 1e-8 (z_g, g̃; x̃5 changes by up to 4e-4 only because the samples miss the peaks of a
/// fast oscillation, which lowers a maximum and cannot create a violation).
inline constexpr double kSlackRel = 1e-4, kSlackAbs = 1e-4;
bool exceeds(double observed, double upper);

/// Whether run r violates a claimed bound (a non-finite run violates every claimed bound).
bool violates(const RunRecord& r, const Predicted& p);

}  // namespace skateproof::campaign
