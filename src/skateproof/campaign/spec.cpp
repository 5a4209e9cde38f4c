#include "skateproof/campaign/spec.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "skateproof/appendix/bounds.hpp"
#include "skateproof/io/files.hpp"
#include "skateproof/io/hash.hpp"
#include "skateproof/io/toml_check.hpp"
#include "skateproof/sim/scenario_toml.hpp"

namespace skateproof::campaign {

namespace {

using tomlcheck::fail;

Range range(const std::string& file, const toml::table& t, const std::string& prefix,
            const std::string& name) {
  const std::string key = prefix + "." + name;
  const toml::node& n = tomlcheck::require(file, t, prefix, name);
  if (const auto* a = n.as_array()) {
    if (a->size() != 2) fail(file, key, "expected a number or [lo, hi]");
    Range r{tomlcheck::number(file, key + "[0]", *a->get(0)),
            tomlcheck::number(file, key + "[1]", *a->get(1))};
    if (!(r.lo <= r.hi)) fail(file, key, "needs lo <= hi");
    return r;
  }
  const double x = tomlcheck::number(file, key, n);
  return {x, x};
}

double positive(const std::string& file, const toml::table& t, const std::string& prefix,
                const std::string& name) {
  const double x = tomlcheck::require_number(file, t, prefix, name);
  if (!(x > 0)) fail(file, tomlcheck::join(prefix, name), "must be positive");
  return x;
}

double nonneg(const std::string& file, const toml::table& t, const std::string& prefix,
              const std::string& name) {
  const double x = tomlcheck::require_number(file, t, prefix, name);
  if (x < 0) fail(file, tomlcheck::join(prefix, name), "must be non-negative");
  return x;
}

long long count(const std::string& file, const toml::table& t, const std::string& prefix,
                const std::string& name, long long min) {
  const std::string key = tomlcheck::join(prefix, name);
  const long long v = tomlcheck::integer(file, key, tomlcheck::require(file, t, prefix, name));
  if (v < min) fail(file, key, "must be at least " + std::to_string(min));
  return v;
}

bool same(const Eigen::Matrix3d& a, const bounds::Mat3& b) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (a(i, j) != b[std::size_t(i)][std::size_t(j)]) return false;
  return true;
}

// The campaign's reference class must lie inside the class the bounds are computed for, and
// its step-1 gains must be the bounds file's: otherwise the prediction is about another loop.
void check_against_bounds(const Campaign& c, const bounds::BoundsInput& b) {
  const std::string& f = c.source;
  const ReferenceSpec& r = c.reference;
  const bounds::ReferenceClass& bc = b.reference;
  if (c.control.step1 != b.gains.step1) fail(f, "control.step1", "differs from " + b.source);
  if (!same(c.control.K_g, b.gains.K_g)) fail(f, "control.K_g", "differs from " + b.source);
  if (c.control.step1 == 24 && !same(c.control.W_g, b.gains.W_g))
    fail(f, "control.W_g", "differs from " + b.source);
  // The bounds file's ε_g is read one ulp up (a class bound): the campaign's must be that
  // value read to nearest.
  if (c.control.step1 == 24 &&
      !(c.control.eps_g <= b.gains.eps_g &&
        std::nextafter(c.control.eps_g, std::numeric_limits<double>::infinity()) >= b.gains.eps_g))
    fail(f, "control.eps_g", "differs from " + b.source);
  if (r.u_r_max > bc.u_r_max) fail(f, "reference.u_r_max", "exceeds u_r_max of " + b.source);
  if (r.u_r3_max > bc.u_r3_max) fail(f, "reference.u_r3_max", "exceeds u_r3_max of " + b.source);
  // The η̄ filter η̄̈ = −a η̄̇ − b(η̄ − η*) from rest, critically damped (a = 2√b): impulse
  // responses b t e^{−√b t} and b(1 − √b t)e^{−√b t}, L¹ norms 1 and 2√b/e, so
  // |η̄| ≤ E and |η̄̇| ≤ (2√b/e) E for |η*| ≤ E.
  const double sb = std::sqrt(c.control.eta_b);
  if (c.control.eta_a != 2 * sb)
    fail(f, "filters.eta_damping",
         "the class bound on eta_bar needs a critically damped filter (eta_damping = 2 "
         "sqrt(eta_stiffness))");
  if (r.eta_star_max > bc.eta_bar_max)
    fail(f, "reference.eta_star_max", "exceeds eta_bar_max of " + b.source);
  if (2 * sb / std::exp(1.0) * r.eta_star_max > bc.eta_bar_dot_max)
    fail(f, "reference.eta_star_max",
         "(2 sqrt(eta_stiffness)/e) eta_star_max exceeds eta_bar_dot_max of " + b.source);
}

}  // namespace

bool Campaign::nominal() const { return friction_k == 0 && !std::isfinite(control.tau_max); }

Campaign load_campaign(const std::string& path) {
  return parse_campaign(tomlcheck::read_text(path), path);
}

Campaign parse_campaign(const std::string& text, const std::string& path) {
  const toml::table root = tomlcheck::parse_text(text, path);
  tomlcheck::reject_unknown(
      path, root, "",
      {"description", "params", "bounds", "controller", "seed", "runs", "t_end", "tail", "plant",
       "control", "switching", "filters", "integrator", "initial", "reference"});
  Campaign c;
  c.source = path;
  if (const toml::node* d = root.get("description")) {
    if (!d->as_string()) fail(path, "description", "expected a string");
    c.description = d->as_string()->get();
  }
  c.params_path = sim::resolve_path(path, tomlcheck::require_string(path, root, "", "params"));
  if (root.get("bounds"))
    c.bounds_path = sim::resolve_path(path, tomlcheck::require_string(path, root, "", "bounds"));
  c.seed = static_cast<std::uint64_t>(count(path, root, "", "seed", 0));
  c.runs = static_cast<long>(count(path, root, "", "runs", 1));
  if (c.runs > kMaxRuns) fail(path, "runs", "must be at most " + std::to_string(kMaxRuns));
  c.t_end = positive(path, root, "", "t_end");
  c.tail = positive(path, root, "", "tail");
  if (!(c.tail < c.t_end)) fail(path, "tail", "must be shorter than t_end");

  const toml::table& pl = tomlcheck::require_table(path, root, "", "plant");
  tomlcheck::reject_unknown(path, pl, "plant", {"friction_k", "tau_max"});
  c.friction_k = nonneg(path, pl, "plant", "friction_k");
  if (pl.get("tau_max")) c.control.tau_max = positive(path, pl, "plant", "tau_max");
  c.controller_path = sim::parse_controller(path, root, c.control);

  const toml::table& in = tomlcheck::require_table(path, root, "", "integrator");
  tomlcheck::reject_unknown(path, in, "integrator",
                            {"abs_tol", "rel_tol", "dt0", "max_steps", "sample"});
  c.abs_tol = positive(path, in, "integrator", "abs_tol");
  c.rel_tol = positive(path, in, "integrator", "rel_tol");
  c.dt0 = positive(path, in, "integrator", "dt0");
  c.sample = positive(path, in, "integrator", "sample");
  c.max_steps = static_cast<long>(count(path, in, "integrator", "max_steps", 1));
  if (!(c.sample < c.tail)) fail(path, "integrator.sample", "must be shorter than tail");

  const toml::table& ini = tomlcheck::require_table(path, root, "", "initial");
  std::set<std::string> names(kInitialNames.begin(), kInitialNames.end());
  tomlcheck::reject_unknown(path, ini, "initial", names);
  for (std::size_t i = 0; i < kInitialNames.size(); ++i)
    c.initial[i] = range(path, ini, "initial", kInitialNames[i]);
  if (!(c.initial[3].lo > -1.5 && c.initial[3].hi < 1.5))
    fail(path, "initial.phi", "must lie in (-1.5, 1.5) rad (|phi| < pi/2)");

  const toml::table& rf = tomlcheck::require_table(path, root, "", "reference");
  tomlcheck::reject_unknown(
      path, rf, "reference",
      {"pieces", "piece_duration", "u_r_max", "u_r3_max", "eta_star_max", "kinds"});
  ReferenceSpec& r = c.reference;
  r.pieces = static_cast<int>(count(path, rf, "reference", "pieces", 0));
  r.piece_duration = range(path, rf, "reference", "piece_duration");
  if (r.pieces > 0 && !(r.piece_duration.lo > 0))
    fail(path, "reference.piece_duration", "must be positive");
  r.u_r_max = nonneg(path, rf, "reference", "u_r_max");
  r.u_r3_max = nonneg(path, rf, "reference", "u_r3_max");
  if (r.u_r3_max > r.u_r_max) fail(path, "reference.u_r3_max", "exceeds u_r_max");
  r.eta_star_max = nonneg(path, rf, "reference", "eta_star_max");
  const toml::table& kt = tomlcheck::require_table(path, rf, "reference", "kinds");
  tomlcheck::reject_unknown(path, kt, "reference.kinds",
                            {kRefKindNames.begin(), kRefKindNames.end()});
  double wsum = 0;
  for (std::size_t k = 0; k < 4; ++k) {
    r.weights[k] =
        kt.get(kRefKindNames[k]) ? nonneg(path, kt, "reference.kinds", kRefKindNames[k]) : 0.0;
    wsum += r.weights[k];
  }
  if (!(wsum > 0)) fail(path, "reference.kinds", "needs a positive weight");
  // The final piece (constant u_r, one mode) must last at least 2·tail: one tail to settle
  // after its switch, one to measure. The limsups of the Appendix are for a class that
  // eventually stops switching (proofs/appendix-bounds.md, caveat).
  if (r.pieces * r.piece_duration.hi > c.t_end - 2 * c.tail)
    fail(path, "reference.piece_duration",
         "pieces * piece_duration[1] must not exceed t_end - 2 tail (the final piece must "
         "cover a settling tail and the measured tail)");

  c.params = model::load_params(c.params_path);
  sim::apply_params(c.params, c.control);
  // λ_ξ of (34): Gershgorin lower bound of λ_min of the symmetric part of K_ξ.
  c.lambda_xi = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    Interval g(c.control.K_xi(i, i));
    for (int j = 0; j < 3; ++j)
      if (j != i)
        g -= abs((Interval(c.control.K_xi(i, j)) + Interval(c.control.K_xi(j, i))) / Interval(2.0));
    c.lambda_xi = std::min(c.lambda_xi, g.lower());
  }
  std::string hashed =
      std::string(kRecordFormat) + "\n" + text + "\n" + io::read_file(c.params_path);
  // The gains are part of what a record was computed with, also when they live in another file.
  if (!c.controller_path.empty()) hashed += "\n" + io::read_file(c.controller_path);
  if (!c.bounds_path.empty()) {
    const bounds::BoundsInput b = bounds::load_bounds_input(c.bounds_path);
    check_against_bounds(c, b);
    hashed += "\n" + io::read_file(c.bounds_path);
  }
  c.hash = io::fnv1a64(hashed);
  return c;
}

std::pair<long, long> shard_range(long runs, int shard_i, int shard_n) {
  const long n = shard_n;
  return {(shard_i - 1) * runs / n, shard_i * runs / n};
}

}  // namespace skateproof::campaign
