#pragma once
/// One closed-loop run of a campaign and its record: the maxima observed over the tail
/// window.
#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "skateproof/control/config.hpp"
#include "skateproof/sim/campaign/spec.hpp"

namespace skateproof::campaign {

enum class RunStatus { kOk, kBudget, kNonFinite };
const char* to_string(RunStatus s);

struct RunRecord {
  long index = 0;
  std::uint64_t seed = 0;
  RunStatus status = RunStatus::kOk;
  std::array<double, kQuantities> observed{};  // max over the tail window; NaN if not ok
  long steps = 0;
  double t_reached = 0;
  std::string kinds;
  bool operator==(const RunRecord& o) const;
};

/// Test hook: a change to the controller applied after loading (e.g. a wrong sign in a gain).
struct RunHooks {
  std::function<void(ControlConfig&)> mutate_control;
};

/// Simulates run `index`; std::nullopt when `cancel` was set during the run.
std::optional<RunRecord> run_one(const Campaign& c, long index, const RunHooks& hooks = {},
                                 const std::atomic<bool>* cancel = nullptr);

}  // namespace skateproof::campaign
