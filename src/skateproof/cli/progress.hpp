#pragma once
/// What the long subcommands (montecarlo, table, map, check) share on the terminal: a progress
/// line on stderr, and Ctrl-C (SIGINT) or SIGTERM that stops the work after the units in hand so
/// that what is done is written. A second Ctrl-C kills at once.
#include <atomic>
#include <chrono>
#include <string>

namespace skateproof::cli {

/// While alive, SIGINT and SIGTERM set a flag instead of killing the process (then fall back to
/// the default action, so a second signal kills); the default handlers come back on destruction.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  /// Set by the first signal; the work polls it between units.
  static const std::atomic<bool>& flag();
  static bool interrupted() { return flag().load(); }
};

/// Test hook (CTest's checks/interrupt_cases.sh): when the environment variable
/// SKATEPROOF_TEST_SIGINT_AFTER is N, the process sends itself SIGINT when `done` reaches N, so
/// that a test interrupts at a known point instead of after a guessed delay. Unset: nothing.
/// With SKATEPROOF_TEST_SIGINT_PID=P as well, the SIGINT goes to process P instead (the MPI
/// tests, checks/mpi_signal.sh: mpirun, as a Ctrl-C at its terminal would).
void test_interrupt_point(long done);

/// A progress line on stderr: "[####   ] 12/40 sets, 5 s elapsed, ETA 11 s". Drawn in place
/// (\r) when stderr is a terminal, refreshed every 0.2 s; otherwise, so that logs stay short, one
/// line every 10 s, and only once the work has run 1 s (quick runs print nothing).
class Progress {
 public:
  Progress(long total, std::string unit);
  /// `done` of `total` units are finished; `already` of them were done before this process
  /// started (resumed), and do not count towards the rate.
  void update(long done, long already = 0);
  /// A new stage (the map learns each round's size as it goes): its total and unit label; the
  /// elapsed time and the ETA restart. Nothing changes when both are as they were.
  void retarget(long total, std::string unit);
  /// Ends the in-place line, if one was drawn.
  void finish();

 private:
  double seconds() const;
  long total_;
  std::string unit_;
  bool tty_, drawn_ = false;
  double last_ = -1e9;
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

}  // namespace skateproof::cli
