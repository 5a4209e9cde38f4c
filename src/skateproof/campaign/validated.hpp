#pragma once
/// Campaign verdicts from enclosures (docs/campaigns.md, "Validated runs"): runs of a
/// campaign integrated by the validated integrator (validated/closed_loop.hpp), each claimed
/// quantity's excess over its finite-window bound enclosed over the whole window [t1, t_end]
/// (t1 = t_end − tail), so that "holds" is a theorem about that run.
#include <array>
#include <atomic>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>

#include "skateproof/campaign/predict.hpp"
#include "skateproof/campaign/run.hpp"

namespace skateproof::campaign {

/// The verdict on one claimed quantity of a validated run:
///   kNotClaimed  the quantity is not claimed (predict.hpp);
///   kHolds       hi ≤ 0: the quantity is at most its bound on the whole window (proven);
///   kAttained    lo ≤ 0 < hi for a bound attained by construction (only x̃4, whose bound
///                |ε5| + δ e^{−λ_ξ τ} the identity x̃4 = z_ξ1 + ε5 sin β attains as z_ξ → 0):
///                the excess is at most w = hi (proven), and no enclosure can show less;
///   kViolated    lo > 0: the true solution is above the bound at some time (a proven
///                counterexample, exit 1);
///   kUnresolved  anything else: lo ≤ 0 < hi for a bound not attained by construction, the
///                precondition κ(|ε5| + δ) < 1 of the z_g and g̃ bounds not proven with δ the
///                upper end of |z_ξ(t1)|, or the validated run stopped before t_end (exit 3).
/// lo and hi enclose the window's largest excess max_t (|q(t)| − bound(t − t1)).
enum class ValidatedVerdict { kNotClaimed, kHolds, kAttained, kViolated, kUnresolved };
const char* to_string(ValidatedVerdict v);

/// The verdict from the enclosure [excess_lo, excess_hi] of a window's largest excess: claimed
/// (the bound is), judged (it has a finite-window form: for z_g and g̃ the precondition is
/// proven), complete (the validated run reached t_end), attainable (x̃4 only). A NaN excess is
/// never a success.
ValidatedVerdict validated_verdict(bool claimed, bool judged, bool complete, bool attainable,
                                   double excess_lo, double excess_hi);

struct ValidatedQuantity {
  ValidatedVerdict verdict = ValidatedVerdict::kNotClaimed;
  double max_lo = 0, max_hi = 0;        // the window's tail maximum of |q| lies in [lo, hi]
  double excess_lo = 0, excess_hi = 0;  // the window's largest excess lies in [lo, hi]
  std::string reason;                   // for kUnresolved
};

struct ValidatedRun {
  long index = 0;
  std::uint64_t seed = 0;
  bool complete = false;  // the validated run reached t_end
  double t_reached = 0;
  std::string stop_reason;     // empty when complete
  long steps = 0, pieces = 0;  // validated steps; window pieces the quantities were enclosed on
  double seconds = 0;
  double delta_hi = 0, z_g_t1_hi = 0;  // upper ends of |z_ξ(t1)|, |z_g(t1)| (0 if not reached)
  double max_width = 0;                // widest state enclosure at the last step's end
  std::array<ValidatedQuantity, kQuantities> q{};
};

/// Test hook and knobs of the validated runs.
struct ValidatedOptions {
  long max_steps = 0;  // > 0: the validated integrator's step budget (test hook)
  int threads = 0;     // 0: oneTBB's default
  const std::atomic<bool>* cancel = nullptr;
};

/// The runs `--validated N` integrates: the first N run indices 0..N−1 (the runs are
/// independent draws, so the first N are as random as any N; the choice depends on N alone,
/// not on threads). Throws InputError when N is not in [0, runs].
std::vector<long> validated_choice(const Campaign& c, long n);

/// Run `index` of the campaign (the float run's draw, make_scenario, and the hooks' controller)
/// through the validated integrator over [t_start, t_end], judged against the bounds of `p`.
ValidatedRun validate_run(const Campaign& c, long index, const Predicted& p,
                          const RunHooks& hooks = {}, const ValidatedOptions& o = {});

/// validate_run for each of `indices` (in parallel; the result in the order of `indices`).
std::vector<ValidatedRun> validate_runs(const Campaign& c, const std::vector<long>& indices,
                                        const Predicted& p, const RunHooks& hooks,
                                        const ValidatedOptions& o);

/// The summary's `validated` object (docs/formats-outputs.md).
nlohmann::ordered_json validated_summary(const std::vector<ValidatedRun>& runs, const Predicted& p);
/// Prints it for people and returns its exit code: 1 when a quantity is violated, else 3
/// when one is unresolved, else 0.
int print_validated(const nlohmann::ordered_json& v, std::ostream& os);

}  // namespace skateproof::campaign
