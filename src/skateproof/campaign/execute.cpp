#include "skateproof/campaign/execute.hpp"

#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>

#include "skateproof/io/files.hpp"
#include "skateproof/io/hash.hpp"
#include "skateproof/campaign/records.hpp"

namespace skateproof::campaign {

RecordLog::RecordLog(const Campaign& c, const Predicted& p, const ExecOptions& o) {
  namespace fs = std::filesystem;
  if (o.shard_n < 1 || o.shard_i < 1 || o.shard_i > o.shard_n)
    throw InputError("--shard: " + std::to_string(o.shard_i) + "/" + std::to_string(o.shard_n) +
                     ": expected I/N with 1 <= I <= N");
  fs::create_directories(o.out);
  const std::string rec = o.out + "/runs.rec";
  const auto [lo, hi] = shard_range(c.runs, o.shard_i, o.shard_n);
  ExecResult& res = res_;
  res.slice_runs = hi - lo;
  std::vector<bool> done(std::size_t(hi - lo), false);
  const std::string header =
      header_lines(c.hash, c.runs, campaign_meta(c, p), o.shard_i, o.shard_n);
  if (fs::exists(rec)) {
    if (!o.resume)
      throw InputError(rec + ": (file): exists; use --resume to continue it, or another --out");
    const RecordFile rf = read_record_file(rec);
    if (rf.hash != c.hash || rf.runs != c.runs)
      throw InputError(rec + ": hash: written for another campaign (hash " + io::hex64(rf.hash) +
                       ", this one " + io::hex64(c.hash) + ")");
    if (rf.shard_i != o.shard_i || rf.shard_n != o.shard_n)
      throw InputError(rec + ": shard: written for shard " + std::to_string(rf.shard_i) + "/" +
                       std::to_string(rf.shard_n));
    for (const RunRecord& r : rf.records) done[std::size_t(r.index - lo)] = true;
    res.records = rf.records;
    res.resumed = static_cast<long>(rf.records.size());
    // Rewrite without the torn line (tmp + rename), then append.
    std::string text = header;
    for (const RunRecord& r : rf.records) text += format_record(r);
    io::write_file_atomic(rec, text);
  } else {
    io::write_file_atomic(rec, header);
  }
  for (long i = lo; i < hi; ++i)
    if (!done[std::size_t(i - lo)]) pending_.push_back(i);

  path_ = rec;
  fd_ = ::open(rec.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd_ < 0)
    throw InputError(rec + ": (file): cannot open for appending (" + std::strerror(errno) + ")");
}

RecordLog::~RecordLog() {
  if (fd_ >= 0) ::close(fd_);
}

void RecordLog::append(const RunRecord& r) {
  const std::string line = format_record(r);
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t k = ::write(fd_, line.data() + done, line.size() - done);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0)
      throw InputError(path_ + ": (file): cannot append a record (" +
                       std::string(k < 0 ? std::strerror(errno) : "nothing written") +
                       "); stopped at once: run the same command with --resume when there is room");
    done += std::size_t(k);
  }
  res_.records.push_back(r);
}

ExecResult RecordLog::finish(bool interrupted) {
  res_.interrupted = interrupted;
  std::sort(res_.records.begin(), res_.records.end(),
            [](const RunRecord& a, const RunRecord& b) { return a.index < b.index; });
  return std::move(res_);
}

ExecResult execute(const Campaign& c, const Predicted& p, const ExecOptions& o) {
  RecordLog log(c, p, o);
  const std::vector<long>& pending = log.pending();
  std::mutex mu;
  std::atomic<bool> stop{false};
  // What the runs in flight poll: the caller's cancel (a signal), mirrored every 10 ms, or a
  // failed append, which sets it at once.
  std::atomic<bool> halt{false};
  bool failed = false;  // under mu
  std::jthread mirror([&](std::stop_token st) {
    while (!st.stop_requested() && !halt.load()) {
      if (o.cancel && o.cancel->load()) halt = true;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  });
  auto body = [&](long i) {
    if (stop.load() || halt.load() || (o.cancel && o.cancel->load())) {
      stop = true;
      return;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const std::optional<RunRecord> r =
        run_one(c, i, o.hooks, &halt,
                [&p](double delta, double z_g_t1) { return window_bound(p, delta, z_g_t1); });
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!r) {
      stop = true;
      return;
    }
    std::lock_guard<std::mutex> lock(mu);
    if (failed) return;  // an append failed: record nothing more
    try {
      log.append(*r);
    } catch (...) {
      failed = true;
      stop = true;
      halt = true;
      throw;  // tbb cancels the runs not started and rethrows once those in flight return
    }
    if (o.progress) o.progress(log.finished(), log.slice_runs(), secs);
  };
  {
    const int threads = o.threads > 0 ? o.threads : tbb::info::default_concurrency();
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism,
                           static_cast<std::size_t>(threads));
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, pending.size(), 1),
        [&](const tbb::blocked_range<std::size_t>& r) {
          for (std::size_t k = r.begin(); k != r.end(); ++k) body(pending[k]);
        },
        tbb::simple_partitioner());
  }
  return log.finish(stop.load());
}

}  // namespace skateproof::campaign
