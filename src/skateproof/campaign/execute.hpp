#pragma once
/// Running a campaign, or one shard of it, on oneTBB, with resume and progress.
#include <atomic>
#include <fstream>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "skateproof/campaign/predict.hpp"
#include "skateproof/campaign/run.hpp"
#include "skateproof/campaign/spec.hpp"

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

/// OUT/runs.rec of the campaign's slice, open for appending: written fresh with its header, or
/// (with `resume`) checked to belong to the same campaign (hash) and slice and rewritten without
/// a torn last line. Without `resume`, an existing OUT/runs.rec is an error (InputError).
/// What execute() runs on, and what rank 0 of an MPI job writes through (dist/transport.hpp).
class RecordLog {
 public:
  RecordLog(const Campaign& c, const Predicted& p, const ExecOptions& o);
  ~RecordLog();
  RecordLog(const RecordLog&) = delete;
  RecordLog& operator=(const RecordLog&) = delete;
  /// The runs of the slice not yet recorded, in index order.
  const std::vector<long>& pending() const { return pending_; }
  /// Appends one finished run with one write(2), so that it is in the file before the next
  /// run is recorded (not thread-safe: callers serialise). A failed or short write (a full
  /// disk, a file-size limit) throws InputError `OUT/runs.rec: (file): cannot append a record
  /// (reason)`: the caller stops at once, and --resume later drops the torn line.
  void append(const RunRecord& r);
  long finished() const { return long(res_.records.size()); }
  long slice_runs() const { return res_.slice_runs; }
  /// The records sorted by index; `interrupted` as given.
  ExecResult finish(bool interrupted);

 private:
  ExecResult res_;
  std::vector<long> pending_;
  std::string path_;
  int fd_ = -1;
};

/// Runs the campaign's slice in parallel, appending each finished run to OUT/runs.rec
/// (RecordLog). A failed append ends it at once: no run starts after it, the runs in flight are
/// cancelled, and the InputError is rethrown.
ExecResult execute(const Campaign& c, const Predicted& p, const ExecOptions& o);

}  // namespace skateproof::campaign
