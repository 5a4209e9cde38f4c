#pragma once
/// Monte-Carlo campaigns against the Appendix bounds (issue 7, parts 2–5).
///
/// A campaign (data/campaigns/*.toml, format in data/campaigns/README.md) draws N closed-loop
/// runs of the nominal model (10) (with optional friction and saturation) from random initial
/// conditions and random piecewise-constant references u_r of a stated class, and measures,
/// over a tail window, the limsup of each bounded quantity of the Appendix:
///   |x̃4|, |x̃5| (49), |z_g| (after (50)), |g̃| ≤ |z_g| + sup|f_g| (15).
/// The predicted bounds come from the rigorous `bounds` code (src/skateproof/appendix/bounds.hpp) for the
/// campaign's parameter set and reference class; they are *claimed* (a violation is exit 1)
/// only for the nominal plant without friction or saturation.
///
/// Reproducibility: run i uses the seed SplitMix64(SplitMix64(seed) + i) in a
/// std::mt19937_64 (whose output sequence the standard fixes), and uniforms built from its raw
/// 64-bit output (never std::uniform_real_distribution, whose output is library-specific), so
/// each run's record is bit-identical for any thread count and any shard split.
#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <ostream>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "skateproof/appendix/bounds.hpp"
#include "skateproof/model/params.hpp"
#include "skateproof/reference/reference.hpp"
#include "skateproof/sim/closed_loop.hpp"
#include "skateproof/sim/scenario.hpp"

namespace skateproof::campaign {

/// The bounded quantities, in the order of every array below.
inline constexpr int kQuantities = 4;
inline constexpr std::array<const char*, kQuantities> kQuantityNames = {"x4_tilde", "x5_tilde",
                                                                        "z_g", "g_tilde"};

/// SplitMix64 (Steele, Lea, Flood 2014): the finaliser of the state x + 0x9e3779b97f4a7c15.
inline std::uint64_t splitmix64(std::uint64_t x) {
  std::uint64_t z = x + 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// The seed of run `index` of a campaign with seed `seed`.
inline std::uint64_t run_seed(std::uint64_t seed, std::uint64_t index) {
  return splitmix64(splitmix64(seed) + index);
}

/// A uniform double in [0, 1) from the top 53 bits of a raw 64-bit draw (exact, portable).
inline double unit_uniform(std::uint64_t raw) { return double(raw >> 11) * 0x1.0p-53; }

struct Range {
  double lo = 0, hi = 0;  // lo == hi: a fixed value
  double at(double u) const { return lo + (hi - lo) * u; }
};

/// Initial-condition components, in draw order: physical state (x, y, θ, φ, v_x, ψ, ψ̇) and
/// the controller's α1, α2, β. g_r = 0; the filters start at rest (η̄ = η̄̇ = 0, θ̄ = θ).
inline constexpr std::array<const char*, 10> kInitialNames = {
    "x", "y", "theta", "phi", "v_x", "psi", "psi_dot", "alpha1", "alpha2", "beta"};

enum class RefKind { kFixed, kRotation, kFeasible, kInfeasible };
inline constexpr std::array<const char*, 4> kRefKindNames = {"fixed", "rotation", "feasible",
                                                             "infeasible"};
inline constexpr std::array<char, 4> kRefKindLetters = {'Z', 'R', 'F', 'I'};

/// The random reference class: `pieces` random pieces of random duration, then a final piece
/// up to t_end; each piece a constant u_r of a random kind (fixed point u_r = 0; pure rotation
/// (0, 0, w); feasible (v, 0, w); infeasible (v, l, w), l ≠ 0), with |u_r| ≤ u_r_max,
/// |u_r3| ≤ u_r3_max and |η*| = |u_r3 u_r1/(u_r1² + reg)| ≤ eta_star_max.
struct ReferenceSpec {
  int pieces = 0;
  Range piece_duration;
  double u_r_max = 0, u_r3_max = 0, eta_star_max = 0;
  std::array<double, 4> weights{};  // by RefKind
};

struct Campaign {
  std::string source, description;
  std::string params_path, bounds_path;  // bounds_path empty: no bound predicted
  Params params;
  ControlConfig control;
  double friction_k = 0;
  std::uint64_t seed = 0;
  long runs = 0;
  double t_end = 0, tail = 0, sample = 0.01;
  double abs_tol = 1e-8, rel_tol = 1e-8, dt0 = 1e-4;
  long max_steps = 0;  // per run; 0: none
  std::array<Range, 10> initial{};
  ReferenceSpec reference;
  std::uint64_t hash = 0;  // of the campaign, parameter and bounds files (format version too)

  /// The case the Appendix is about: model (10) without friction or saturation.
  bool nominal() const;
};

/// Loads and validates a campaign; throws InputError (`FILE: KEY: problem`).
Campaign load_campaign(const std::string& path);

/// Predicted limsups (upper ends) per quantity; +∞ where nothing is predicted.
struct Predicted {
  std::array<double, kQuantities> upper{};
  std::array<bool, kQuantities> claimed{};  // a violation of a claimed bound is exit 1
  std::string regime = "none";              // "proven", "outside" or "none" (no bounds file)
  double factor = 0;                        // ε̄_h/ε_h (lower end), 0 when none
};

/// The mapping from the rigorous bounds to the quantities: (49) always; (50) and
/// |g̃| ≤ |z_g| + sup|f_g| only in the proven regime. Claimed only when `nominal`.
Predicted predicted_from(const bounds::BoundsResult& r, bool nominal);

/// Runs `certify` (constants) and `bounds::compute` for the campaign; regime "none" without
/// a bounds file. Throws InputError when hypothesis 1 is not certified.
Predicted predict(const Campaign& c, int threads = 0);

/// One drawn run.
struct RunSpec {
  long index = 0;
  std::uint64_t seed = 0;
  std::array<double, 10> initial{};
  std::vector<RefPiece> pieces;
  std::string kinds;  // one letter per piece (kRefKindLetters)
};

RunSpec draw_run(const Campaign& c, long index);

/// The simulation scenario of a drawn run (nominal plant).
Scenario make_scenario(const Campaign& c, const RunSpec& r);

enum class RunStatus { kOk, kBudget, kNonFinite };
const char* to_string(RunStatus s);

struct RunRecord {
  long index = 0;
  std::uint64_t seed = 0;
  RunStatus status = RunStatus::kOk;
  std::array<double, kQuantities> observed{};  // max over the tail window; NaN if not ok
  long steps = 0;
  double t_reached = 0;
  std::string kinds;
  bool operator==(const RunRecord& o) const;
};

/// Test hook: a change to the controller applied after loading (e.g. a wrong sign in a gain).
struct RunHooks {
  std::function<void(ControlConfig&)> mutate_control;
};

/// Simulates run `index`; std::nullopt when `cancel` was set during the run.
std::optional<RunRecord> run_one(const Campaign& c, long index, const RunHooks& hooks = {},
                                 const std::atomic<bool>* cancel = nullptr);

/// Relative and absolute slack above a predicted bound before an observation counts as a
/// violation: it must dominate the integration error of the tail maxima. bench_campaign
/// measures their change under 100× tighter tolerances: ≤ 2.2e-5 on the Sec. V campaign
/// at 1e-8 (z_g, g̃; x̃5 changes by up to 4e-4 only because the samples miss the peaks of a
/// fast oscillation, which lowers a maximum and cannot create a violation).
inline constexpr double kSlackRel = 1e-4, kSlackAbs = 1e-4;
bool exceeds(double observed, double upper);

/// Whether run r violates a claimed bound (a non-finite run violates every claimed bound).
bool violates(const RunRecord& r, const Predicted& p);

/// Slice I of N (1 ≤ I ≤ N) of runs [0, R): [(I−1)R/N, IR/N).
std::pair<long, long> shard_range(long runs, int shard_i, int shard_n);

// ---- result files -------------------------------------------------------------------------

/// Campaign facts stored in every result file, so `merge` needs only the shards.
nlohmann::ordered_json campaign_meta(const Campaign& c, const Predicted& p);
Predicted predicted_from_meta(const nlohmann::ordered_json& meta);

/// An append-only result file (DIR/runs.rec): a header line, a meta line (JSON), then one
/// line per finished run, each line ending in its own FNV-1a checksum. A torn last line (a
/// kill during a write) is detected and dropped; any other damage is an error.
struct RecordFile {
  std::uint64_t hash = 0;
  long runs = 0;
  int shard_i = 1, shard_n = 1;
  nlohmann::ordered_json meta;
  std::vector<RunRecord> records;  // file order
  bool torn_tail = false;
};

std::string header_lines(std::uint64_t hash, long runs, const nlohmann::ordered_json& meta,
                         int shard_i, int shard_n);
std::string format_record(const RunRecord& r);
/// Reads and validates; throws InputError (`FILE: line N: problem`).
RecordFile read_record_file(const std::string& path);

/// The summary of a set of runs (sorted by index; any order in): depends only on the meta
/// and the records, so an unsharded run and a merge of shards give identical bytes.
nlohmann::ordered_json summarize(const nlohmann::ordered_json& meta,
                                 std::vector<RunRecord> records);

/// Writes DIR/runs.csv, DIR/summary.json (each via tmp + rename) and the histograms
/// (DIR/histograms.gp, hist_<quantity>.png/.svg); returns false if gnuplot failed.
bool write_outputs(const std::string& dir, const nlohmann::ordered_json& meta,
                   const std::vector<RunRecord>& records, const nlohmann::ordered_json& summary);

/// The runs of several shard files of one campaign, checked: same hash, runs and meta; no
/// run twice; none missing; no torn last line. Throws InputError (one line) otherwise.
struct Merged {
  std::uint64_t hash = 0;
  long runs = 0;
  nlohmann::ordered_json meta;
  std::vector<RunRecord> records;  // sorted by index
};
Merged merge_record_files(const std::vector<std::string>& paths);

/// Writes OUT/runs.rec of a merged campaign (tmp + rename; refuses to overwrite).
void write_merged_records(const std::string& out, const Merged& m);

/// Prints the summary for people (violations first, with their seeds) and returns the exit
/// code (DESIGN.md): 1 when a claimed bound is violated, 3 when runs are missing or stopped
/// by the step budget, else 0.
int print_summary(const nlohmann::ordered_json& summary, std::ostream& os);

// ---- execution ----------------------------------------------------------------------------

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
  long resumed = 0;   // records found in the file at start
  bool interrupted = false;
};

/// Runs the campaign's slice in parallel, appending each finished run to OUT/runs.rec.
/// Without `resume`, an existing OUT/runs.rec is an error (InputError); with it, the file must
/// belong to the same campaign (hash) and slice.
ExecResult execute(const Campaign& c, const Predicted& p, const ExecOptions& o);

}  // namespace skateproof::campaign
