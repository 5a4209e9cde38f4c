// The MPI side of transport.hpp: point-to-point messages of bytes on MPI_COMM_WORLD.
//   worker -> 0, tag kTagUp:   [concurrency] once, then the results of each chunk:
//                              [count] ([unit] [length] bytes)*
//   0 -> worker, tag kTagDown: a chunk [count] ([unit] [length] bytes)*; count 0 means stop.
// Waiting is by MPI_Iprobe and short sleeps, not a blocking receive: OpenMPI's blocking calls
// spin, and an idle rank would take a core from the ranks that compute on it.
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <thread>

#include "skateproof/dist/transport.hpp"

namespace skateproof::dist {
namespace {

constexpr int kTagUp = 1, kTagDown = 2;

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

struct Item {
  std::uint64_t unit = 0;
  std::string bytes;
};

std::string encode(const std::vector<Item>& items) {
  std::string b;
  put_u64(b, items.size());
  for (const Item& it : items) {
    put_u64(b, it.unit);
    put_u64(b, it.bytes.size());
    b += it.bytes;
  }
  return b;
}

std::vector<Item> decode(const std::string& b) {
  std::size_t at = 0;
  const std::uint64_t n = get_u64(b, at);
  std::vector<Item> items;
  for (std::uint64_t i = 0; i < n; ++i) {
    Item it;
    it.unit = get_u64(b, at);
    const std::uint64_t len = get_u64(b, at);
    if (at + len > b.size()) throw std::logic_error("distribute: truncated message");
    it.bytes = b.substr(at, len);
    at += len;
    items.push_back(std::move(it));
  }
  return items;
}

void send(int to, int tag, const std::string& b) {
  if (b.size() > std::size_t(INT32_MAX)) throw std::logic_error("distribute: message over 2 GiB");
  MPI_Send(b.data(), int(b.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD);
}

// Waits up to `patience` for a message (any source when from < 0); false when none came.
bool poll(int from, int tag, MPI_Status& st, std::chrono::milliseconds patience) {
  const auto until = std::chrono::steady_clock::now() + patience;
  auto nap = std::chrono::microseconds(20);
  for (;;) {
    int flag = 0;
    MPI_Iprobe(from < 0 ? MPI_ANY_SOURCE : from, tag, MPI_COMM_WORLD, &flag, &st);
    if (flag) return true;
    if (std::chrono::steady_clock::now() > until) return false;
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

}  // namespace

Session::Session() {
  if (!launched_by_mpi()) return;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  initialised_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

// Set once rank 0's dispatcher has sent every worker home.
static bool g_workers_released = false;

Session::~Session() {
  // Unwinding from an error (bad input is found by every rank alike): a rank whose workers are
  // not known to be home leaves without MPI_Finalize, which would wait for them; the launcher
  // then ends the job with this process's exit code.
  if (!initialised_ || (std::uncaught_exceptions() > 0 && !(rank_ == 0 && g_workers_released)))
    return;
  MPI_Finalize();
}

Dispatcher::Dispatcher(const Session& s)
    : size_(s.size()), concurrency_(std::size_t(s.size()), 0), idle_(std::size_t(s.size()), false) {
  if (s.rank() != 0 || !s.distributed())
    throw std::logic_error("distribute: the dispatcher is rank 0 of several");
}

Dispatcher::~Dispatcher() {
  // Every worker is idle between rounds (round() returns only with no chunk in flight); those
  // that never asked yet get their stop when their first message arrives.
  const std::string stop = encode({});
  for (int w = 1; w < size_; ++w) {
    if (!idle_[std::size_t(w)]) {
      MPI_Status st;
      while (!poll(w, kTagUp, st, std::chrono::milliseconds(1000))) {
      }
      receive(st);
    }
    send(w, kTagDown, stop);
  }
  g_workers_released = true;
}

bool Dispatcher::round(const std::vector<std::string>& units,
                       const std::function<void(std::size_t, std::string&&)>& on_result,
                       const std::atomic<bool>* cancel) {
  const std::size_t n = units.size();
  const long workers = size_ - 1;
  std::size_t next = 0, finished = 0;
  long busy = 0;  // workers with a chunk
  bool draining = false;
  std::exception_ptr failure;
  // Guided chunks: a share of what is left, at least the worker's threads, at most 4 times them.
  const auto give = [&](int w) {
    if (draining || next == n) return false;
    const long conc = std::max(1L, concurrency_[std::size_t(w)]);
    const long share = long((n - next + std::size_t(2 * workers) - 1) / std::size_t(2 * workers));
    const std::size_t size = std::min(n - next, std::size_t(std::clamp(share, conc, 4 * conc)));
    std::vector<Item> chunk;
    for (std::size_t k = next; k < next + size; ++k) chunk.push_back({k, units[k]});
    next += size;
    send(w, kTagDown, encode(chunk));
    idle_[std::size_t(w)] = false;
    ++busy;
    ++stats_.chunks;
    return true;
  };
  for (int w = 1; w < size_; ++w)
    if (idle_[std::size_t(w)]) give(w);
  while (busy > 0 || (!draining && next < n)) {
    if (cancel && cancel->load()) draining = true;
    if (busy == 0 && draining) break;
    MPI_Status st;
    if (!poll(-1, kTagUp, st, std::chrono::milliseconds(50))) continue;
    const auto t0 = std::chrono::steady_clock::now();
    const int w = st.MPI_SOURCE;
    const std::string msg = receive(st);
    if (concurrency_[std::size_t(w)] == 0) {  // its first request: [concurrency]
      std::size_t at = 0;
      concurrency_[std::size_t(w)] = std::max<long>(1, long(get_u64(msg, at)));
    } else {
      for (Item& it : decode(msg)) {
        if (it.unit >= n) throw std::logic_error("distribute: result for an unknown unit");
        if (it.bytes.empty() || failure) continue;
        try {
          on_result(std::size_t(it.unit), std::move(it.bytes));
          ++finished;
          ++stats_.units;
        } catch (...) {
          failure = std::current_exception();
          draining = true;
        }
      }
      --busy;
    }
    idle_[std::size_t(w)] = true;
    give(w);
    stats_.busy_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  if (failure) std::rethrow_exception(failure);
  return finished == n;
}

void serve(const Session& s, long concurrency, const Compute& compute) {
  long kill_after = -1;
  if (const char* h = std::getenv("SKATEPROOF_TEST_KILL_RANK")) {
    int r = -1;
    long k = -1;
    if (std::sscanf(h, "%d:%ld", &r, &k) == 2 && r == s.rank()) kill_after = k;
  }
  std::string hello;
  put_u64(hello, std::uint64_t(std::max(1L, concurrency)));
  send(0, kTagUp, hello);
  long done = 0;
  for (;;) {
    MPI_Status st;
    while (!poll(0, kTagDown, st, std::chrono::milliseconds(1000))) {
    }
    std::vector<Item> chunk = decode(receive(st));
    if (chunk.empty()) return;
    if (kill_after >= 0 && done >= kill_after) {
      std::fprintf(stderr, "skateproof: TEST HOOK: rank %d kills itself after %ld units\n",
                   s.rank(), done);
      std::raise(SIGKILL);
    }
    std::vector<std::string> in;
    for (Item& it : chunk) in.push_back(std::move(it.bytes));
    try {
      std::vector<std::string> out = compute(in);
      if (out.size() != chunk.size()) throw std::logic_error("distribute: results per chunk");
      for (std::size_t k = 0; k < chunk.size(); ++k) {
        chunk[k].bytes = std::move(out[k]);
        done += !chunk[k].bytes.empty();
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "skateproof: internal error on rank %d: %s\n", s.rank(), e.what());
      MPI_Abort(MPI_COMM_WORLD, 4);
    }
    send(0, kTagUp, encode(chunk));
  }
}

}  // namespace skateproof::dist
