#pragma once
/// How a long call of the module runs: the work on a thread of its own, the calling Python
/// thread waiting with the GIL released, waking every 50 ms to check for Ctrl-C
/// (PyErr_CheckSignals) and to hand the progress to the Python callback. So the callback is
/// always called on the caller's thread with the GIL held, and the work never touches Python.
#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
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

/// Runs each task on an idle thread of its own, kept for the next call instead of a fresh
/// std::thread per call: a fresh thread costs oneTBB's set-up of an external thread (about
/// 10 ms per certify call, docs/python.md#speed). Never destroyed (a detached thread outliving
/// the interpreter's exit must find it), so it is allocated once and not freed.
class Workers {
 public:
  static Workers& get() {
    static Workers* w = new Workers;
    return *w;
  }
  void run(std::function<void()> task) {
    std::lock_guard<std::mutex> lock(m_);
    tasks_.push_back(std::move(task));
    if (idle_ == 0)
      std::thread([this] { loop(); }).detach();
    else
      cv_.notify_one();
  }

 private:
  void loop() {
    std::unique_lock<std::mutex> lock(m_);
    for (;;) {
      ++idle_;
      cv_.wait(lock, [this] { return !tasks_.empty(); });
      --idle_;
      std::function<void()> task = std::move(tasks_.front());
      tasks_.pop_front();
      lock.unlock();
      task();
      lock.lock();
    }
  }
  std::mutex m_;
  std::condition_variable cv_;
  std::deque<std::function<void()>> tasks_;
  int idle_ = 0;
};

/// The result of a long call and whether Ctrl-C cut it short (the caller raises
/// skateproof.Interrupted with what is done).
template <typename R>
struct Outcome {
  R value;
  bool interrupted = false;
};

/// Runs `work(Control&) -> R` (copyable) as described above. `cancellable`: the work stops soon
/// after Control::cancel is set, and its result (what is done) is returned marked interrupted. A
/// work that cannot stop (certify has no cancel hook) is left to finish on its own thread (it owns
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
  auto task = std::make_shared<Work>(std::move(work));
  Workers::get().run([sh, task]() {
    Work& job = *task;
    try {
      sh->result.emplace(job(sh->control));
    } catch (...) {
      sh->error = std::current_exception();
    }
    {
      std::lock_guard<std::mutex> lock(sh->m);
      sh->finished = true;
    }
    sh->cv.notify_all();
  });
  // Waits for the task's end (it always ends: the worker then takes the next task).
  const auto join = [&sh] {
    std::unique_lock<std::mutex> lock(sh->m);
    sh->cv.wait(lock, [&] { return sh->finished; });
  };
  // The callback raised: the work stops, and the exception goes on once it has.
  const auto stop = [&] {
    sh->control.cancel.store(true);
    py::gil_scoped_release nogil;
    join();
  };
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
      if (!cancellable) throw py::error_already_set();  // the task ends on its own
      interrupted = true;
      PyErr_Clear();  // raised again by the caller, with what is done
    }
    const long d = sh->control.done.load();
    if (!interrupted && !progress.is_none() && d != shown && d >= 0) {
      shown = d;
      try {
        progress(d, sh->control.total.load());
      } catch (py::error_already_set& e) {
        // Ctrl-C while the callback ran is Ctrl-C, as above.
        const bool ctrl_c = e.matches(PyExc_KeyboardInterrupt);
        if (ctrl_c && !cancellable) {
          sh->control.cancel.store(true);
          throw;
        }
        if (!ctrl_c) {
          stop();
          throw;
        }
        sh->control.cancel.store(true);
        interrupted = true;
      } catch (...) {
        stop();
        throw;
      }
    }
    if (finished) break;
  }
  if (sh->error) std::rethrow_exception(sh->error);
  return {std::move(*sh->result), interrupted};
}

}  // namespace skateproof::python
