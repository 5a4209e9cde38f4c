#pragma once
/// How a long call of the module runs: the work on a thread of its own, the calling Python
/// thread waiting with the GIL released, waking every 50 ms to check for Ctrl-C
/// (PyErr_CheckSignals) and to hand the progress to the Python callback. So the callback is
/// always called on the caller's thread with the GIL held, and the work never touches Python.
#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

namespace skateproof::python {

/// What the work sees: the cancel flag (set on Ctrl-C or when the progress callback raised)
/// and where it reports its progress (any thread).
struct Control {
  std::atomic<bool> cancel{false};
  std::atomic<long> done{-1}, total{0};
  void report(long d, long t) {
    total.store(t);
    done.store(d);
  }
};

/// The result of a long call and whether Ctrl-C cut it short (the caller raises
/// skateproof.Interrupted with what is done).
template <typename R>
struct Outcome {
  R value;
  bool interrupted = false;
};

/// Runs `work(Control&) -> R` as described above. `cancellable`: the work stops soon after
/// Control::cancel is set, and its result (what is done) is returned marked interrupted. A work
/// that cannot stop (certify has no cancel hook) is left to finish on its own thread (it owns
/// everything it reads) and KeyboardInterrupt is raised at once. Exceptions of the work are
/// rethrown here (pybind11 translates them).
template <typename R, typename Work>
Outcome<R> run_long(Work work, const pybind11::object& progress, bool cancellable) {
  namespace py = pybind11;
  struct Shared {
    std::mutex m;
    std::condition_variable cv;
    bool finished = false;
    Control control;
    std::optional<R> result;
    std::exception_ptr error;
  };
  auto sh = std::make_shared<Shared>();
  std::thread th([sh, work = std::move(work)]() mutable {
    try {
      sh->result.emplace(work(sh->control));
    } catch (...) {
      sh->error = std::current_exception();
    }
    {
      std::lock_guard<std::mutex> lock(sh->m);
      sh->finished = true;
    }
    sh->cv.notify_all();
  });
  bool interrupted = false;
  long shown = -1;
  for (;;) {
    bool finished = false;
    {
      py::gil_scoped_release nogil;
      std::unique_lock<std::mutex> lock(sh->m);
      finished = sh->cv.wait_for(lock, std::chrono::milliseconds(50), [&] { return sh->finished; });
    }
    if (!interrupted && PyErr_CheckSignals() != 0) {
      sh->control.cancel.store(true);
      if (!cancellable) {
        th.detach();
        throw py::error_already_set();
      }
      interrupted = true;
      PyErr_Clear();  // raised again by the caller, with what is done
    }
    const long d = sh->control.done.load();
    if (!interrupted && !progress.is_none() && d != shown && d >= 0) {
      shown = d;
      try {
        progress(d, sh->control.total.load());
      } catch (...) {
        sh->control.cancel.store(true);
        {
          py::gil_scoped_release nogil;
          th.join();
        }
        throw;
      }
    }
    if (finished) break;
  }
  {
    py::gil_scoped_release nogil;
    th.join();
  }
  if (sh->error) std::rethrow_exception(sh->error);
  return {std::move(*sh->result), interrupted};
}

}  // namespace skateproof::python
