#pragma once
/// One closed-loop run of a campaign and its record: the maxima observed over the tail
/// window, and the check of every sample of that window against the finite-window bounds
/// (proofs/appendix-bounds.md §8).
#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "skateproof/control/config.hpp"
#include "skateproof/campaign/spec.hpp"

namespace skateproof::campaign {

enum class RunStatus { kOk, kBudget, kNonFinite };
const char* to_string(RunStatus s);

struct RunRecord {
  long index = 0;
  std::uint64_t seed = 0;
  RunStatus status = RunStatus::kOk;
  std::array<double, kQuantities> observed{};  // max over the tail window; NaN if not ok
  /// max over the window's samples of observed(t)/bound(t) (finite-window form); NaN where
  /// no bound is predicted or the run is not ok.
  std::array<double, kQuantities> window_ratio{};
  unsigned window_violations = 0;  // bit q: some sample exceeds bound q (with the slack)
  double z_g_t1 = 0, z_xi_t1 = 0;  // |z_g|, |z_ξ| at the window's first sample t1
  long steps = 0;
  double t_reached = 0;
  std::string kinds;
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
  bool any = false;  // false: no bound at all
  double delta = 0, z_g_t1 = 0, lambda_xi = 0;
  double x4 = 0, x5 = 0, c5 = 0, f_g = 0;
  bool z_claim = false;
  double a = 0, B = 0;
  std::array<double, kQuantities> at(double tau) const;
};
using MakeWindow = std::function<WindowBound(double delta, double z_g_t1)>;

/// Simulates run `index` and checks each sample of its tail window against the bounds that
/// `window` builds (none when empty); std::nullopt when `cancel` was set during the run.
std::optional<RunRecord> run_one(const Campaign& c, long index, const RunHooks& hooks = {},
                                 const std::atomic<bool>* cancel = nullptr,
                                 const MakeWindow& window = {});

}  // namespace skateproof::campaign
