#pragma once
/// The predicted bounds of a campaign, from the rigorous Appendix code (appendix/bounds.hpp),
/// their finite-window form (proofs/appendix-bounds.md §8), and what counts as violating them.
#include <array>
#include <optional>
#include <string>

#include "skateproof/appendix/bounds.hpp"
#include "skateproof/campaign/run.hpp"
#include "skateproof/campaign/spec.hpp"

namespace skateproof::campaign {

/// Predicted limsups (upper ends) per quantity; +∞ where nothing is predicted.
struct Predicted {
  std::array<double, kQuantities> upper{};  // the limsups (asymptotic form)
  std::array<bool, kQuantities> claimed{};  // a violation of a claimed bound is exit 1
  std::optional<bounds::Regime> regime;     // nullopt: none predicted (no bounds file)
  std::string reason;  // the verdict's reason, e.g. "proven: kappa |eps5| <= 0.41 < 1"
  double kappa_upper = 0, kappa_attained = 0, kappa_eps5_upper = 0;
  double lambda_xi = 0;  // the campaign's λ_ξ (lower bound)
  /// The rigorous result the finite-window bounds are computed from (absent without a bounds
  /// file, and in a Predicted read back from a result file's meta).
  std::optional<bounds::BoundsResult> sharp;
};

/// The mapping from the rigorous bounds to the quantities: (49') always; §8's |z_g| and
/// |g̃| ≤ |z_g| + sup|f_g| only in the proven regime. Claimed only when `nominal` and
/// λ_ξ > 0 (the decay of z_ξ that (49') rests on).
Predicted predicted_from(const bounds::BoundsResult& r, bool nominal, double lambda_xi);

/// Runs `certify` (hypothesis 1) and `bounds::compute` for the campaign; regime "none" without
/// a bounds file. Throws InputError when hypothesis 1 is not certified. `kappa_scale` ≠ 1 is
/// the wrong-bound test hook of bounds::Options.
Predicted predict(const Campaign& c, int threads = 0, double kappa_scale = 1.0);

/// The finite-window bounds of a run with δ = |z_ξ(t1)| and |z_g(t1)| = z_g_t1: the small-gain
/// coefficients at X4 = |ε5| + δ, X5 = X5 + c5 δ (no z_g bound when κ X4 < 1 is not proven).
WindowBound window_bound(const Predicted& p, double delta, double z_g_t1);

/// Whether run r violates a claimed bound in its finite-window form after refereeing
/// (run.hpp's Verdict: above 1 + e at the floor tolerance), or is non-finite (which violates
/// every claimed bound).
bool violates(const RunRecord& r, const Predicted& p);

/// Whether quantity q of run r was checked against its claimed bound: true when q is not
/// claimed or the run is not ok (those count as violations or unfinished runs); false when the
/// bound is claimed but the run has no finite-window bound for it (window_ratio NaN: for z_g
/// and g~ the small-gain condition kappa (|eps5| + |z_xi(t1)|) < 1 is not proven at the window
/// start). A campaign with such a run is not a success (summary.hpp: exit 3).
bool checked_on(const RunRecord& r, const Predicted& p, std::size_t q);

/// Whether quantity q of run r is claimed and unresolved: a referee run stopped (run.hpp's
/// Verdict::kUnresolved). A campaign with such a run is not a success (exit 3).
bool unresolved_on(const RunRecord& r, const Predicted& p, std::size_t q);

}  // namespace skateproof::campaign
