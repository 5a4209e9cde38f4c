#include "skateproof/cli/progress.hpp"

#include <signal.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <utility>

namespace skateproof::cli {

namespace {
std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);  // so the handler may store to it

extern "C" void on_interrupt(int sig) {
  g_interrupted.store(true);
  std::signal(sig, SIG_DFL);  // a second signal kills at once
}
}  // namespace

InterruptGuard::InterruptGuard() {
  g_interrupted.store(false);
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
}

InterruptGuard::~InterruptGuard() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

const std::atomic<bool>& InterruptGuard::flag() { return g_interrupted; }

void test_interrupt_point(long done) {
  static const long after = [] {
    const char* v = std::getenv("SKATEPROOF_TEST_SIGINT_AFTER");
    return v ? std::strtol(v, nullptr, 10) : -1L;
  }();
  static const pid_t target = [] {
    const char* v = std::getenv("SKATEPROOF_TEST_SIGINT_PID");
    return v ? pid_t(std::strtol(v, nullptr, 10)) : pid_t(0);
  }();
  static bool fired = false;  // once: mpirun takes a second SIGINT as "kill at once"
  if (after < 0 || done != after || fired) return;
  fired = true;
  if (target > 0)
    ::kill(target, SIGINT);
  else
    std::raise(SIGINT);
}

Progress::Progress(long total, std::string unit)
    : total_(total), unit_(std::move(unit)), tty_(isatty(2) != 0) {}

double Progress::seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
}

void Progress::retarget(long total, std::string unit) {
  if (total == total_ && unit == unit_) return;
  total_ = total;
  unit_ = std::move(unit);
  t0_ = std::chrono::steady_clock::now();  // elapsed and ETA are of the new stage
}

void Progress::update(long done, long already) {
  const double el = seconds();
  if (!tty_ && el < 1) return;
  if (done < total_ && el - last_ < (tty_ ? 0.2 : 10.0)) return;
  last_ = el;
  const long fresh = done - already;
  const double eta = fresh > 0 ? el / double(fresh) * double(total_ - done) : 0;
  const int w = 30, fill = total_ > 0 ? int(w * done / total_) : w;
  std::fprintf(stderr, "%s[%.*s%*s] %ld/%ld %s, %.0f s elapsed, ETA %.0f s%s", tty_ ? "\r" : "",
               fill, "##############################", w - fill, "", done, total_, unit_.c_str(),
               el, eta, tty_ ? "\033[K" : "\n");
  drawn_ = true;
}

void Progress::finish() {
  if (drawn_ && tty_) std::fputc('\n', stderr);
  drawn_ = false;
}

}  // namespace skateproof::cli
