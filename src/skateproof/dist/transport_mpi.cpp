// The MPI side of transport.hpp: point-to-point messages of bytes on MPI_COMM_WORLD.
//   0 -> worker, tag kTagStart: [ok] [bytes]                 once, before any work (StartGate)
//   worker -> 0, tag kTagUp:    [kind] [flags] [concurrency] [count] ([id] [seconds] [len] bytes)*
//                               kind hello (first), results, bye (the answer to stop)
//   0 -> worker, tag kTagDown:  [kind] [count] ([id] [len] bytes)*   kind chunk or stop
// A result with no bytes is a unit the worker did not finish. Unit ids are unique across the
// rounds of one dispatcher, so a late result (from a stalled worker, or an earlier round) is
// recognised and dropped. Waiting is by MPI_Iprobe and short sleeps, not a blocking receive:
// OpenMPI's blocking calls spin, and an idle rank would take a core from the ranks computing.
#include <mpi.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <exception>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "skateproof/dist/transport.hpp"

namespace skateproof::dist {
namespace {

constexpr int kTagUp = 1, kTagDown = 2, kTagStart = 3;
constexpr std::uint64_t kHello = 0, kResults = 1, kBye = 2;  // up
constexpr std::uint64_t kChunk = 0, kStop = 1;               // down
constexpr std::uint64_t kFlagInterrupted = 1;

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void put_u64(std::string& b, std::uint64_t x) {
  char c[8];
  std::memcpy(c, &x, 8);
  b.append(c, 8);
}

std::uint64_t get_u64(const std::string& b, std::size_t& at) {
  if (at + 8 > b.size()) throw std::logic_error("distribute: truncated message");
  std::uint64_t x = 0;
  std::memcpy(&x, b.data() + at, 8);
  at += 8;
  return x;
}

std::string get_bytes(const std::string& b, std::size_t& at) {
  const std::uint64_t len = get_u64(b, at);
  if (len > b.size() - at) throw std::logic_error("distribute: truncated message");
  std::string s = b.substr(at, len);
  at += len;
  return s;
}

struct Item {
  std::uint64_t id = 0;
  double seconds = 0;  // up only: the worker's compute time
  std::string bytes;
};

struct Up {
  std::uint64_t kind = kResults, flags = 0, concurrency = 0;
  std::vector<Item> items;
};

std::string encode_up(const Up& u) {
  std::string b;
  for (std::uint64_t x : {u.kind, u.flags, u.concurrency, std::uint64_t(u.items.size())})
    put_u64(b, x);
  for (const Item& it : u.items) {
    put_u64(b, it.id);
    std::uint64_t s = 0;
    std::memcpy(&s, &it.seconds, 8);
    put_u64(b, s);
    put_u64(b, it.bytes.size());
    b += it.bytes;
  }
  return b;
}

Up decode_up(const std::string& b) {
  std::size_t at = 0;
  Up u;
  u.kind = get_u64(b, at);
  u.flags = get_u64(b, at);
  u.concurrency = get_u64(b, at);
  const std::uint64_t n = get_u64(b, at);
  for (std::uint64_t i = 0; i < n; ++i) {
    Item it;
    it.id = get_u64(b, at);
    const std::uint64_t s = get_u64(b, at);
    std::memcpy(&it.seconds, &s, 8);
    it.bytes = get_bytes(b, at);
    u.items.push_back(std::move(it));
  }
  return u;
}

std::string encode_down(std::uint64_t kind, const std::vector<Item>& items) {
  std::string b;
  put_u64(b, kind);
  put_u64(b, items.size());
  for (const Item& it : items) {
    put_u64(b, it.id);
    put_u64(b, it.bytes.size());
    b += it.bytes;
  }
  return b;
}

std::vector<Item> decode_down(const std::string& b, std::uint64_t& kind) {
  std::size_t at = 0;
  kind = get_u64(b, at);
  const std::uint64_t n = get_u64(b, at);
  std::vector<Item> items;
  for (std::uint64_t i = 0; i < n; ++i) {
    Item it;
    it.id = get_u64(b, at);
    it.bytes = get_bytes(b, at);
    items.push_back(std::move(it));
  }
  return items;
}

void send(int to, int tag, const std::string& b) {
  if (b.size() > std::size_t(INT32_MAX)) throw std::logic_error("distribute: message over 2 GiB");
  MPI_Send(b.data(), int(b.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD);
}

bool probe(int from, int tag, MPI_Status& st) {
  int flag = 0;
  MPI_Iprobe(from < 0 ? MPI_ANY_SOURCE : from, tag, MPI_COMM_WORLD, &flag, &st);
  return flag != 0;
}

// Waits up to `patience` for a message (any source when from < 0); false when none came.
bool poll(int from, int tag, MPI_Status& st, std::chrono::milliseconds patience) {
  const auto until = Clock::now() + patience;
  auto nap = std::chrono::microseconds(20);
  for (;;) {
    if (probe(from, tag, st)) return true;
    if (Clock::now() > until) return false;
    std::this_thread::sleep_for(nap);
    nap = std::min(nap * 2, std::chrono::microseconds(2000));
  }
}

std::string receive(const MPI_Status& st) {
  int n = 0;
  MPI_Get_count(&st, MPI_BYTE, &n);
  std::string b(std::size_t(n), '\0');
  MPI_Recv(b.data(), n, MPI_BYTE, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return b;
}

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

// A test hook's K for this rank ("R:K" in the variable), or -1.
long hook_for(const char* var, int rank) {
  const char* h = std::getenv(var);
  int r = -1;
  long k = -1;
  if (h && std::sscanf(h, "%d:%ld", &r, &k) == 2 && r == rank) return k;
  return -1;
}

// Set once rank 0 has sent every worker home (or told them to leave before starting), and the
// number of workers that did not answer the stop.
bool g_workers_released = false;
int g_unresponsive = 0;

}  // namespace

Session::Session() {
  if (!launched_by_mpi()) return;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  initialised_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Session::~Session() {
  // Unwinding from an error: a rank whose workers are not known to be home leaves without
  // MPI_Finalize, which would wait for them; the launcher then ends the job with this process's
  // exit code.
  if (!initialised_ || (std::uncaught_exceptions() > 0 && !(rank_ == 0 && g_workers_released)))
    return;
  if (rank_ == 0 && g_unresponsive > 0) return;  // leave() ends the job; not reached normally
  MPI_Finalize();
}

int Session::leave(int code) const {
  if (!initialised_ || rank_ != 0) return code;
  // mpirun exits 1 when it was signalled itself, whatever the ranks return (OpenMPI 4.1): say
  // what rank 0 decided.
  if (code == 3 && distributed())
    std::fprintf(stderr,
                 "skateproof: rank 0 exits 3 (incomplete); under mpirun signalled with "
                 "Ctrl-C, mpirun itself exits 1 whatever its ranks return\n");
  if (g_unresponsive == 0) return code;
  std::fprintf(stderr,
               "skateproof: %d worker(s) did not answer within the grace period (stalled); the "
               "outputs are written; ending the job without waiting for them (exit %d)\n",
               g_unresponsive, code);
  std::fflush(stdout);
  std::fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, code);
  return code;
}

StartGate::StartGate(const Session& s) : s_(s) {
  if (s.rank() != 0 || !s.distributed())
    throw std::logic_error("distribute: the start gate is rank 0's of several");
}

void StartGate::open(const std::string& bytes) {
  std::string b;
  put_u64(b, 1);
  put_u64(b, bytes.size());
  b += bytes;
  for (int w = 1; w < s_.size(); ++w) send(w, kTagStart, b);
  sent_ = true;
}

StartGate::~StartGate() {
  if (sent_) return;
  std::string b;
  put_u64(b, 0);
  put_u64(b, 0);
  for (int w = 1; w < s_.size(); ++w) send(w, kTagStart, b);
  g_workers_released = true;  // they leave at once: rank 0 may finalise
}

std::optional<std::string> await_start(const Session&) {
  MPI_Status st;
  while (!poll(0, kTagStart, st, std::chrono::milliseconds(1000))) {
  }
  const std::string b = receive(st);
  std::size_t at = 0;
  if (get_u64(b, at) == 0) return std::nullopt;
  return get_bytes(b, at);
}

Dispatcher::Dispatcher(const Session& s, Timing t)
    : size_(s.size()),
      timing_(t),
      concurrency_(std::size_t(s.size()), 0),
      suspect_(std::size_t(s.size()), false) {
  if (s.rank() != 0 || !s.distributed())
    throw std::logic_error("distribute: the dispatcher is rank 0 of several");
}

Dispatcher::~Dispatcher() {
  // Every worker gets its stop at once (a small message: MPI delivers it eagerly, even to a
  // stopped process); then each has the grace period to say goodbye.
  const std::string stop = encode_down(kStop, {});
  for (int w = 1; w < size_; ++w) send(w, kTagDown, stop);
  std::vector<bool> bye(std::size_t(size_), false);
  int missing = size_ - 1;
  const auto t0 = Clock::now();
  // At least 0.1 s: a live worker answers in milliseconds, even with --grace 0.
  const double patience = std::max(0.1, timing_.grace_seconds);
  while (missing > 0 && since(t0) < patience) {
    MPI_Status st;
    if (!poll(-1, kTagUp, st, std::chrono::milliseconds(20))) continue;
    const Up u = decode_up(receive(st));
    if (u.kind == kBye && !bye[std::size_t(st.MPI_SOURCE)]) {
      bye[std::size_t(st.MPI_SOURCE)] = true;
      --missing;
    }
  }
  g_unresponsive = missing;
  g_workers_released = true;
}

double Dispatcher::stall_timeout() const {
  if (timing_.stall_seconds > 0) return timing_.stall_seconds;
  if (stats_.unit_seconds_max <= 0) return std::numeric_limits<double>::infinity();
  return std::max(kStallFloorSeconds, kStallFactor * stats_.unit_seconds_max);
}

bool Dispatcher::round(const std::vector<std::string>& units,
                       const std::function<void(std::size_t, std::string&&)>& on_result,
                       const std::atomic<bool>* cancel) {
  const std::size_t n = units.size();
  const std::uint64_t base = next_id_;
  next_id_ += n;
  const long workers = size_ - 1;
  std::vector<int> owner(n, -1);
  std::vector<bool> done(n, false);  // its result was taken
  std::vector<long> held(std::size_t(size_), 0);
  std::vector<Clock::time_point> heard(std::size_t(size_), Clock::now());
  std::deque<std::size_t> pending;
  for (std::size_t k = 0; k < n; ++k) pending.push_back(k);
  std::size_t finished = 0;
  bool draining = false;
  Clock::time_point deadline;
  // Keeps a worker's threads fed: a chunk whenever it holds fewer than its threads plus a spare
  // half (so a thread that finishes finds a unit waiting), topped up to that plus a guided share
  // of what is left (fewer messages early, small chunks at the end).
  const auto give = [&](int w) {
    const long c = concurrency_[std::size_t(w)];
    if (draining || pending.empty() || c == 0 || suspect_[std::size_t(w)]) return;
    const long spare = std::max(1L, c / 2);
    if (held[std::size_t(w)] >= c + spare) return;
    const long guided = std::min(3 * c, long(pending.size()) / (2 * workers));
    const std::size_t size =
        std::min(pending.size(), std::size_t(c + spare + guided - held[std::size_t(w)]));
    std::vector<Item> chunk;
    for (std::size_t i = 0; i < size; ++i) {
      const std::size_t k = pending.front();
      pending.pop_front();
      owner[k] = w;
      chunk.push_back({base + k, 0, units[k]});
    }
    if (held[std::size_t(w)] == 0) heard[std::size_t(w)] = Clock::now();  // silent since now
    held[std::size_t(w)] += long(size);
    send(w, kTagDown, encode_down(kChunk, chunk));
    ++stats_.chunks;
  };
  const auto drain = [&] {
    if (draining) return;
    draining = true;
    deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                  std::chrono::duration<double>(timing_.grace_seconds));
  };
  for (int w = 1; w < size_; ++w) give(w);
  while (finished < n) {
    if (cancel && cancel->load()) drain();
    if (draining) {
      long in_flight = 0;
      for (int w = 1; w < size_; ++w)
        if (!suspect_[std::size_t(w)]) in_flight += held[std::size_t(w)];
      if (in_flight == 0 || Clock::now() > deadline) break;
    }
    const double stall = stall_timeout();
    for (int w = 1; w < size_; ++w) {
      if (suspect_[std::size_t(w)] || held[std::size_t(w)] == 0 ||
          since(heard[std::size_t(w)]) <= stall)
        continue;
      suspect_[std::size_t(w)] = true;
      ++stats_.stalls;
      std::fprintf(
          stderr,
          "skateproof: rank %d sent nothing for %.3g s (stall timeout) while holding %ld "
          "units; they go to the other ranks (what it sends for them once they are given again is "
          "dropped)\n",
          w, since(heard[std::size_t(w)]), held[std::size_t(w)]);
      for (std::size_t k = n; k-- > 0;)  // back to the front of the queue, in order
        if (owner[k] == w) {
          owner[k] = -1;
          pending.push_front(k);
          ++stats_.redispatched;
        }
      held[std::size_t(w)] = 0;
      for (int v = 1; v < size_; ++v) give(v);
    }
    MPI_Status st;
    if (!poll(-1, kTagUp, st, std::chrono::milliseconds(20))) continue;
    const auto t0 = Clock::now();
    const int w = st.MPI_SOURCE;
    const Up u = decode_up(receive(st));
    heard[std::size_t(w)] = t0;
    if (suspect_[std::size_t(w)]) {
      suspect_[std::size_t(w)] = false;
      std::fprintf(stderr, "skateproof: rank %d is heard from again; it gets new units\n", w);
    }
    if (u.flags & kFlagInterrupted) drain();
    if (u.kind == kHello) concurrency_[std::size_t(w)] = std::max<long>(1, long(u.concurrency));
    std::vector<std::pair<std::size_t, std::string>> accepted;
    for (const Item& it : u.items) {
      const std::size_t k = std::size_t(it.id - base);
      // Late: another round, done already, or given to another worker since. A unit taken back
      // from this worker and not yet given again is still welcome (a worker wrongly thought
      // stalled must not lose all its work).
      if (it.id < base || k >= n || done[k] || (owner[k] != w && owner[k] != -1)) {
        ++stats_.dropped;
        continue;
      }
      if (owner[k] == w) {
        --held[std::size_t(w)];
      } else {  // back in the queue: take it out
        if (it.bytes.empty()) continue;
        const auto at = std::find(pending.begin(), pending.end(), k);
        if (at != pending.end()) pending.erase(at);
      }
      owner[k] = -1;
      if (it.bytes.empty()) {  // not finished (the worker was interrupted)
        if (!draining) pending.push_front(k);
        continue;
      }
      stats_.unit_seconds_sum += it.seconds;
      stats_.unit_seconds_max = std::max(stats_.unit_seconds_max, it.seconds);
      done[k] = true;
      accepted.emplace_back(k, it.bytes);
    }
    give(w);  // before recording: the worker computes while rank 0 writes
    for (auto& [k, bytes] : accepted) {
      on_result(k, std::move(bytes));  // a failure (exception) ends the round here
      ++finished;
      ++stats_.units;
    }
    stats_.busy_seconds += since(t0);
  }
  return finished == n;
}

void serve(const Session& s, long concurrency, const Compute& compute,
           const std::atomic<bool>* interrupt) {
  const long kill_after = hook_for("SKATEPROOF_TEST_KILL_RANK", s.rank());
  const long stop_after = hook_for("SKATEPROOF_TEST_STOP_RANK", s.rank());
  const long c = std::max(1L, concurrency);
  // The arena's c threads compute; this thread only talks to rank 0 (MPI_THREAD_FUNNELED), so
  // the pool needs one slot more than the arena.
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, std::size_t(c + 1));
  tbb::task_arena arena(int(c), 0);
  std::mutex mu;
  std::condition_variable ready;
  std::vector<Item> outbox;
  std::string failure;
  long in_hand = 0, done = 0;
  std::atomic<bool> cancel{false};
  bool told = false, stopped = false;
  send(0, kTagUp, encode_up({kHello, 0, std::uint64_t(c), {}}));
  auto nap = std::chrono::microseconds(20);
  while (!stopped) {
    if (interrupt && interrupt->load() && !cancel.load()) cancel = true;
    Up up;
    {
      const std::lock_guard<std::mutex> lock(mu);
      if (!failure.empty()) {
        std::fprintf(stderr, "skateproof: internal error on rank %d: %s\n", s.rank(),
                     failure.c_str());
        MPI_Abort(MPI_COMM_WORLD, 4);
      }
      up.items.swap(outbox);
    }
    const bool tell = cancel.load() && !told && interrupt && interrupt->load();
    if (!up.items.empty() || tell) {
      for (const Item& it : up.items) done += !it.bytes.empty();
      up.flags = tell ? kFlagInterrupted : 0;
      told = told || tell;
      send(0, kTagUp, encode_up(up));
      nap = std::chrono::microseconds(20);
    }
    MPI_Status st;
    if (probe(0, kTagDown, st)) {
      std::uint64_t kind = 0;
      std::vector<Item> chunk = decode_down(receive(st), kind);
      if (kind == kStop) {
        stopped = true;
        break;
      }
      if (kill_after >= 0 && done >= kill_after) {
        std::fprintf(stderr, "skateproof: TEST HOOK: rank %d kills itself after %ld units\n",
                     s.rank(), done);
        std::raise(SIGKILL);
      }
      if (stop_after >= 0 && done >= stop_after) {
        std::fprintf(stderr, "skateproof: TEST HOOK: rank %d stops itself after %ld units\n",
                     s.rank(), done);
        std::raise(SIGSTOP);
      }
      {
        const std::lock_guard<std::mutex> lock(mu);
        in_hand += long(chunk.size());
      }
      for (Item& it : chunk)
        arena.enqueue([&, it = std::move(it)] {
          Item r{it.id, 0, {}};
          std::string error;
          if (!cancel.load()) {
            const auto t0 = Clock::now();
            try {
              r.bytes = compute(it.bytes, cancel);
            } catch (const std::exception& e) {
              error = e.what();
            }
            r.seconds = since(t0);
          }
          const std::lock_guard<std::mutex> lock(mu);
          if (!error.empty() && failure.empty()) failure = error;
          outbox.push_back(std::move(r));
          --in_hand;
          ready.notify_one();
        });
      nap = std::chrono::microseconds(20);
      continue;
    }
    std::unique_lock<std::mutex> lock(mu);
    ready.wait_for(lock, nap, [&] { return !outbox.empty() || !failure.empty(); });
    nap = std::min(nap * 2, std::chrono::microseconds(2000));
  }
  cancel = true;  // what still runs is not wanted any more
  send(0, kTagUp, encode_up({kBye, 0, 0, {}}));
  {
    const std::lock_guard<std::mutex> lock(mu);
    if (in_hand == 0) return;
  }
  // Units still running (a table row or a map cell does not stop half-way): leave without them.
  // MPI_Finalize returns once rank 0 has written its outputs and finalised too.
  std::fflush(stdout);
  std::fflush(stderr);
  MPI_Finalize();
  std::_Exit(0);
}

}  // namespace skateproof::dist
