#pragma once
/// One closed-loop run of a campaign and its record: the maxima observed over the tail
/// window, and the check of every sample of that window against the finite-window bounds
/// (proofs/appendix-bounds.md §8).
#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>

#include "skateproof/control/config.hpp"
#include "skateproof/campaign/spec.hpp"

namespace skateproof::campaign {

enum class RunStatus { kOk, kBudget, kNonFinite };
const char* to_string(RunStatus s);

/// The verdict on one claimed quantity of a run (docs/campaigns.md, "Refereeing"):
///   kNone       not judged (not claimed, the run is not ok, or no finite-window bound: the
///               quantity is not checked, predict.hpp's checked_on);
///   kHolds      window ratio <= 1 at the campaign tolerance;
///   kHeld       above 1 at the campaign tolerance, <= 1 on a refereed (tighter) run;
///   kAttained   above 1 on the refereed run by at most the estimated error e;
///   kViolated   above 1 + kRefereeDecisive e on a refereed run (or, for a gross excess, at
///               the campaign tolerance with e from a looser run), or above 1 + e at the floor
///               tolerance (or with no tighter run possible): exit 1;
///   kUnresolved a referee run stopped (step budget, non-finite, no finite-window bound): exit 3;
///   kSkipped    above 1 at the campaign tolerance, not refereed further: the run already
///               violates another claimed bound (the looser run decided it).
enum class Verdict : char {
  kNone = '-',
  kHolds = 'H',
  kHeld = 'R',
  kAttained = 'A',
  kViolated = 'V',
  kUnresolved = 'U',
  kSkipped = 'S'
};

/// Refereeing a run above a claimed bound: each level re-runs it with both tolerances divided
/// by kRefereeFactor (never below kRefereeFloor) and a step budget kRefereeBudget times larger.
/// An excess above kRefereeDecisive times its estimated error is a violation at once. A gross
/// excess (ratio >= 1 + kRefereeGross) is first compared with one run kRefereeFactor times
/// looser, which costs less than a tighter one (a broken controller's runs are stiff).
inline constexpr double kRefereeFactor = 100, kRefereeFloor = 1e-12, kRefereeDecisive = 100,
                        kRefereeGross = 0.5;
inline constexpr long kRefereeBudget = 4;

/// One level of refereeing for one quantity: `ratio` the window ratio of the refereed run,
/// `previous` the ratio of the run one level looser, `at_floor` whether the refereed run is at
/// the floor tolerance. The estimated error is e = |ratio - previous|. Returns kHeld (ratio <=
/// 1), kAttained (ratio - 1 <= e), kViolated (ratio - 1 > kRefereeDecisive e, or at the floor
/// ratio - 1 > e), kUnresolved (ratio or previous NaN: no finite-window bound on one of the two
/// runs), else kNone: not decided at this level, referee once more.
Verdict referee_step(double ratio, double previous, bool at_floor);

inline constexpr std::array<double, kQuantities> nan4() {
  constexpr double n = std::numeric_limits<double>::quiet_NaN();
  return {n, n, n, n};
}

struct RunRecord {
  long index = 0;
  std::uint64_t seed = 0;
  RunStatus status = RunStatus::kOk;
  std::array<double, kQuantities> observed{};  // max over the tail window; NaN if not ok
  /// max over the window's samples of observed(t)/bound(t) (finite-window form); NaN where
  /// no bound is predicted or the run is not ok. At the campaign tolerance, as are observed,
  /// z_g_t1, z_xi_t1, steps and t_reached.
  std::array<double, kQuantities> window_ratio{};
  unsigned window_violations = 0;  // bit q: verdict[q] is kViolated
  double z_g_t1 = 0, z_xi_t1 = 0;  // |z_g|, |z_ξ| at the window's first sample t1
  long steps = 0;
  double t_reached = 0;
  std::string kinds;
  /// Refereeing: the levels run (0: none), the steps they took, how the last one ended, and per
  /// quantity the verdict, and where refereed the window ratio judged (that of the level that
  /// decided it) and its estimated error e; NaN where not refereed.
  int referee_levels = 0;
  long referee_steps = 0;
  RunStatus referee_status = RunStatus::kOk;  // of the last refereed run
  std::array<Verdict, kQuantities> verdict{Verdict::kNone, Verdict::kNone, Verdict::kNone,
                                           Verdict::kNone};
  std::array<double, kQuantities> referee_ratio = nan4(), referee_error = nan4();
  bool operator==(const RunRecord& o) const;
};

/// Test hook: a change to the controller applied after loading (e.g. a wrong sign in a gain).
struct RunHooks {
  std::function<void(ControlConfig&)> mutate_control;
};

/// The finite-window bounds of one run at τ = t − t1 (proofs/appendix-bounds.md §8), given
/// δ = |z_ξ(t1)| and |z_g(t1)| (predict.hpp's window_bound builds it); +∞ where nothing is
/// predicted:
///   |x̃4| ≤ x4 + δ e^{−λ_ξ τ}, |x̃5| ≤ x5 + c5 δ e^{−λ_ξ τ},
///   |z_g| ≤ B + (|z_g(t1)| − B)⁺ e^{−a τ} (if z_claim), |g̃| ≤ that + f_g.
struct WindowBound {
  bool any = false;                         // false: no bound at all
  std::array<bool, kQuantities> claimed{};  // the claimed ones are judged (and refereed)
  double delta = 0, z_g_t1 = 0, lambda_xi = 0;
  double x4 = 0, x5 = 0, c5 = 0, f_g = 0;
  bool z_claim = false;
  double a = 0, B = 0;
  std::array<double, kQuantities> at(double tau) const;
  /// The same formulas on any scalar T, with `decay(x)` = e^{−x} and `pos(x)` = max(0, x)
  /// (double: std::exp(−x) and std::max, bitwise at(); Interval: validated::exp_neg and its
  /// interval form, campaign/validated.cpp). Requires `any`; the entries nothing is predicted
  /// for (z_g and g̃ without z_claim) are `none`.
  template <typename T, typename Decay, typename Pos>
  std::array<T, kQuantities> at_on(const T& tau, const Decay& decay, const Pos& pos,
                                   const T& none) const {
    std::array<T, kQuantities> b{none, none, none, none};
    const T dx = T(delta) * decay(T(lambda_xi) * tau);
    b[0] = T(x4) + dx;
    b[1] = T(x5) + T(c5) * dx;
    if (z_claim) {
      b[2] = T(B) + pos(T(z_g_t1) - T(B)) * decay(T(a) * tau);
      b[3] = b[2] + T(f_g);
    }
    return b;
  }
};
using MakeWindow = std::function<WindowBound(double delta, double z_g_t1)>;

/// Simulates run `index` and checks each sample of its tail window against the bounds that
/// `window` builds (none when empty); a run above a claimed bound is refereed (Verdict,
/// referee_step) by re-running it at tighter tolerances. std::nullopt when `cancel` was set
/// during a run.
std::optional<RunRecord> run_one(const Campaign& c, long index, const RunHooks& hooks = {},
                                 const std::atomic<bool>* cancel = nullptr,
                                 const MakeWindow& window = {});

}  // namespace skateproof::campaign
