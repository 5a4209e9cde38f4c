#pragma once
/// Work units across MPI ranks (docs/mpi.md), for `montecarlo`, `table` and `map`.
///
/// Rank 0 is the dispatcher and the only writer: it hands out chunks of opaque work units
/// (strings) to the workers, which ask for more when they finish one, so a slow unit holds up
/// only its own chunk. A worker computes its chunk with its own oneTBB pool and sends back one
/// serialised result per unit; rank 0 receives them in arrival order and the command puts them
/// in the one-process order before writing anything, so the outputs are the same bytes for any
/// number of ranks. Nothing numerical happens here.
///
/// Built without MPI (SKATEPROOF_MPI=OFF), or started without mpirun/srun, Session::distributed()
/// is false and the commands take their one-process path; MPI_Init is never called then.
///
/// Test hook (CTest's killed-worker test, checks/mpi.cmake): with the environment variable
/// SKATEPROOF_TEST_KILL_RANK=R:K, rank R kills itself with SIGKILL when it receives a chunk after
/// having finished K units, as a node failure would.
#include <atomic>
#include <cstddef>
#include <functional>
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

 private:
  int rank_ = 0, size_ = 1;
  bool initialised_ = false;
};

/// What rank 0 measured of its own work (the benchmark's dispatch cost).
struct DispatchStats {
  long units = 0, chunks = 0;
  double busy_seconds = 0;  // receiving, decoding, on_result and sending: not the waiting
};

/// Rank 0's side. Workers stay with the dispatcher across rounds (map's depths); the
/// destructor sends them home.
class Dispatcher {
 public:
  explicit Dispatcher(const Session& s);
  ~Dispatcher();
  Dispatcher(const Dispatcher&) = delete;
  Dispatcher& operator=(const Dispatcher&) = delete;

  /// Hands out `units` until every one has come back, calling on_result(k, result) for unit k
  /// as results arrive (an empty result: the worker did not finish it, e.g. cancelled). When
  /// *cancel becomes true no further chunk goes out and the chunks in flight are awaited.
  /// Returns false if some unit was not handed out or not finished. An exception thrown by
  /// on_result stops the round the same way and is rethrown once no chunk is in flight.
  bool round(const std::vector<std::string>& units,
             const std::function<void(std::size_t, std::string&&)>& on_result,
             const std::atomic<bool>* cancel = nullptr);
  const DispatchStats& stats() const { return stats_; }

 private:
  int size_;
  std::vector<long> concurrency_;  // per rank; 0 until its first message
  std::vector<bool> idle_;         // its request is waiting for a chunk
  DispatchStats stats_;
};

/// A worker's computation of one chunk: one result per unit, in the same order ("" for a unit it
/// did not finish).
using Compute = std::function<std::vector<std::string>(const std::vector<std::string>& units)>;

/// A worker's side: asks for chunks and computes them until rank 0 says stop. `concurrency` is
/// the worker's thread count (what chunk sizes are scaled by). An exception from `compute`
/// aborts the whole job (exit 4): a worker never decides alone to give up.
void serve(const Session& s, long concurrency, const Compute& compute);

}  // namespace skateproof::dist
