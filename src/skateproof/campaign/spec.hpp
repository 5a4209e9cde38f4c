#pragma once
/// The campaign file (data/campaigns/*.toml, format in docs/): its loader, and the
/// per-run seeds that make every run reproducible on its own.
#include <array>
#include <cstdint>
#include <string>

#include "skateproof/control/config.hpp"
#include "skateproof/model/params.hpp"

namespace skateproof::campaign {

/// The version of the campaign and record formats; part of every campaign hash.
inline constexpr const char* kRecordFormat = "skateproof-montecarlo-v3";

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
  std::string controller_path;           // empty: [control], ... inline
  model::Params params;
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
  double lambda_xi = 0;  // lower bound of λ_min((K_ξ + K_ξᵀ)/2) (Gershgorin): the rate of (34)

  /// The case the Appendix is about: model (10) without friction or saturation.
  bool nominal() const;
};

/// The most runs a campaign (and so a runs.rec file) may have: one bit each for the
/// duplicate check, and (I − 1)·R in shard_range far from overflow.
inline constexpr long kMaxRuns = 100'000'000;

/// Loads and validates a campaign; throws InputError (`FILE: KEY: problem`).
Campaign load_campaign(const std::string& path);
/// The same on TOML text, named `path` in messages (the hash covers `text`); the files it names
/// are resolved against the folder of `path` (the current one when it has none).
Campaign parse_campaign(const std::string& text, const std::string& path);

/// Slice I of N (1 ≤ I ≤ N) of runs [0, R): [(I−1)R/N, IR/N).
std::pair<long, long> shard_range(long runs, int shard_i, int shard_n);

}  // namespace skateproof::campaign
