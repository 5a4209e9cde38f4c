#pragma once
/// Work units across MPI ranks (docs/mpi.md), for `montecarlo`, `table` and `map`.
///
/// Rank 0 is the dispatcher and the only writer: it hands out opaque work units (strings) to the
/// workers, tops each worker up before its queue runs dry (prefetch), and receives one
/// serialised result per unit, in arrival order; the command puts them in the one-process order
/// before writing anything, so the outputs are the same bytes for any number of ranks. A
/// worker's threads take its units one at a time, and each result goes back as soon as it is
/// done, so one slow unit holds up only its own thread. Nothing numerical happens here.
///
/// Faults (docs/mpi.md, "Faults"):
/// - a signal (SIGINT, SIGTERM) on rank 0 or on any worker stops the dispatch; rank 0 waits up
///   to Timing::grace_seconds for the units in flight and returns what it has;
/// - a worker that sends nothing for the stall timeout while it holds units loses them to the
///   others; what it sends later for a unit given to another worker since, or done, is dropped,
///   so each unit is counted once (a unit not yet given again is taken);
/// - at the end, a worker that does not answer the stop within the grace period is not waited
///   for: Session::leave ends the job with MPI_Abort and rank 0's exit code.
///
/// Built without MPI (SKATEPROOF_MPI=OFF), or started without mpirun/srun, Session::distributed()
/// is false and the commands take their one-process path; MPI_Init is never called then.
///
/// Test hooks (CTest, checks/mpi.cmake): with the environment variable
/// SKATEPROOF_TEST_KILL_RANK=R:K, rank R kills itself with SIGKILL when it receives a chunk after
/// having finished K units, as a node failure would; with SKATEPROOF_TEST_STOP_RANK=R:K it stops
/// itself with SIGSTOP instead, as a hung node would.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace skateproof::dist {

/// MPI for the lifetime of the object, when the process was started by an MPI launcher
/// (OpenMPI's or PMIx's environment) and MPI was built in.
class Session {
 public:
  Session();
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  /// More than one rank: rank 0 dispatches, the others serve.
  bool distributed() const { return size_ > 1; }
  /// The command's exit code, passed through. On rank 0, once its outputs are written: when a
  /// worker did not answer the stop within the grace period (stalled), MPI_Finalize would wait
  /// for it, so the job is ended here with MPI_Abort(code) instead.
  int leave(int code) const;

 private:
  int rank_ = 0, size_ = 1;
  bool initialised_ = false;
};

/// Rank 0's start-up word to the workers. Rank 0 alone reads and checks the inputs, makes the
/// output folder and computes what the workers need (the campaign's bounds), so that an error
/// is printed once; then open() sends each worker those bytes. Destroyed without open() (rank 0
/// failed: the exception is on its way to the user), it tells the workers to leave quietly.
class StartGate {
 public:
  explicit StartGate(const Session& s);
  ~StartGate();
  StartGate(const StartGate&) = delete;
  StartGate& operator=(const StartGate&) = delete;
  void open(const std::string& bytes);

 private:
  const Session& s_;
  bool sent_ = false;
};

/// A worker's side of StartGate: the bytes rank 0 sent, or nullopt when rank 0 failed (it has
/// printed why and exits with its code; the worker prints nothing and exits 0, so that the
/// launcher reports rank 0).
std::optional<std::string> await_start(const Session& s);

/// How long rank 0 waits.
struct Timing {
  /// After a signal: for the units in flight; at the end: for the workers' goodbyes. mpirun
  /// kills the ranks 1 s after it sends them SIGTERM (odls_base_sigkill_timeout), so the
  /// default leaves rank 0 time to write.
  double grace_seconds = 0.5;
  /// A worker holding units that sends nothing for this long is stalled: its units go to the
  /// others. 0: kStallFactor times the longest unit seen so far, at least kStallFloorSeconds
  /// (and no stall is declared before a unit has come back).
  double stall_seconds = 0;
};
inline constexpr double kStallFactor = 10, kStallFloorSeconds = 30;

/// What rank 0 measured (the benchmark's figures and the stall default).
struct DispatchStats {
  long units = 0, chunks = 0;
  double busy_seconds = 0;  // receiving, decoding, on_result and sending: not the waiting
  double unit_seconds_sum = 0, unit_seconds_max = 0;  // the workers' compute time per unit
  long stalls = 0, redispatched = 0, dropped = 0;     // stalled workers, their units, late results
};

/// Rank 0's side. Workers stay with the dispatcher across rounds (map's depths); the
/// destructor sends them home.
class Dispatcher {
 public:
  explicit Dispatcher(const Session& s, Timing t = {});
  ~Dispatcher();
  Dispatcher(const Dispatcher&) = delete;
  Dispatcher& operator=(const Dispatcher&) = delete;

  /// Hands out `units` until every one has come back, calling on_result(k, result) for unit k
  /// as results arrive. When *cancel becomes true, or a worker reports a signal, no further unit
  /// goes out and the units in flight are awaited for the grace period. Returns false if some
  /// unit did not come back. An exception thrown by on_result (a failed write) ends the round at
  /// once and is rethrown: nothing more is handed out or recorded.
  bool round(const std::vector<std::string>& units,
             const std::function<void(std::size_t, std::string&&)>& on_result,
             const std::atomic<bool>* cancel = nullptr);
  const DispatchStats& stats() const { return stats_; }

 private:
  double stall_timeout() const;
  int size_;
  Timing timing_;
  std::uint64_t next_id_ = 0;      // unit ids are unique across rounds: late results are known
  std::vector<long> concurrency_;  // per rank; 0 until its hello
  std::vector<bool> suspect_;      // stalled: given nothing until it is heard from again
  DispatchStats stats_;
};

/// A worker's computation of one unit, called on the worker's threads, several at once: the
/// result, or "" when it did not finish (`cancel` became true: rank 0 said stop, or a signal).
using Compute =
    std::function<std::string(const std::string& unit, const std::atomic<bool>& cancel)>;

/// A worker's side: computes units on `concurrency` threads, one unit at a time per thread,
/// until rank 0 says stop. When *interrupt becomes true (the worker's own signal), it starts
/// nothing more, tells rank 0, and sends what its running units return. An exception from
/// `compute` aborts the whole job (exit 4): a worker never decides alone to give up. If units are
/// still running when rank 0 says stop, the process ends in here (MPI_Finalize, then exit 0)
/// rather than wait for them.
void serve(const Session& s, long concurrency, const Compute& compute,
           const std::atomic<bool>* interrupt = nullptr);

}  // namespace skateproof::dist
