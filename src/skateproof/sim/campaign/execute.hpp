#pragma once
/// Running a campaign, or one shard of it, on oneTBB, with resume and progress.
#include <atomic>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "skateproof/sim/campaign/predict.hpp"
#include "skateproof/sim/campaign/run.hpp"
#include "skateproof/sim/campaign/spec.hpp"

namespace skateproof::campaign {

struct ExecOptions {
  std::string out = "mc-out";
  int threads = 0;  // 0: oneTBB's default
  int shard_i = 1, shard_n = 1;
  bool resume = false;
  RunHooks hooks;
  const std::atomic<bool>* cancel = nullptr;
  /// After each finished run: (runs done in this slice, runs in the slice, seconds of the run).
  std::function<void(long, long, double)> progress;
};

struct ExecResult {
  std::vector<RunRecord> records;  // sorted by index: all finished runs of the slice
  long slice_runs = 0;
  long resumed = 0;  // records found in the file at start
  bool interrupted = false;
};

/// Runs the campaign's slice in parallel, appending each finished run to OUT/runs.rec.
/// Without `resume`, an existing OUT/runs.rec is an error (InputError); with it, the file must
/// belong to the same campaign (hash) and slice.
ExecResult execute(const Campaign& c, const Predicted& p, const ExecOptions& o);

}  // namespace skateproof::campaign
