#include "skateproof/sim/campaign/campaign.hpp"

#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <random>
#include <set>
#include <sstream>

#include "skateproof/appendix/constants.hpp"
#include "skateproof/certify/certify.hpp"
#include "skateproof/io/toml_check.hpp"
#include "skateproof/sim/scenario_toml.hpp"

namespace skateproof::campaign {

namespace {

using tomlcheck::fail;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr const char* kFormat = "skateproof-montecarlo-v1";

std::uint64_t fnv1a(const std::string& s, std::uint64_t h = 0xcbf29ce484222325ULL) {
  for (unsigned char ch : s) {
    h ^= ch;
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string hex64(std::uint64_t x) {
  char b[24];
  std::snprintf(b, sizeof b, "%016" PRIx64, x);
  return b;
}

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
  if (r.u_r_max > bc.u_r_max) fail(f, "reference.u_r_max", "exceeds u_r_max of " + b.source);
  if (r.u_r3_max > bc.u_r3_max) fail(f, "reference.u_r3_max", "exceeds u_r3_max of " + b.source);
  // The η̄ filter η̄̈ = −a η̄̇ − b(η̄ − η*) from rest, critically damped (a = 2√b): impulse
  // responses b t e^{−√b t} and b(1 − √b t)e^{−√b t}, L¹ norms 1 and 2√b/e, so
  // |η̄| ≤ E and |η̄̇| ≤ (2√b/e) E for |η*| ≤ E.
  const double sb = std::sqrt(c.control.eta_b);
  if (c.control.eta_a != 2 * sb)
    fail(f, "filters.eta_damping",
         "the class bound on eta_bar needs a critically damped filter (eta_damping = 2 sqrt(eta_stiffness))");
  if (r.eta_star_max > bc.eta_bar_max)
    fail(f, "reference.eta_star_max", "exceeds eta_bar_max of " + b.source);
  if (2 * sb / std::exp(1.0) * r.eta_star_max > bc.eta_bar_dot_max)
    fail(f, "reference.eta_star_max",
         "(2 sqrt(eta_stiffness)/e) eta_star_max exceeds eta_bar_dot_max of " + b.source);
}

}  // namespace

bool Campaign::nominal() const { return friction_k == 0 && !std::isfinite(control.tau_max); }

Campaign load_campaign(const std::string& path) {
  const toml::table root = tomlcheck::parse(path);
  tomlcheck::reject_unknown(path, root, "",
                            {"description", "params", "bounds", "seed", "runs", "t_end", "tail",
                             "plant", "control", "switching", "filters", "integrator", "initial",
                             "reference"});
  Campaign c;
  c.source = path;
  if (const toml::node* d = root.get("description")) {
    if (!d->as_string()) fail(path, "description", "expected a string");
    c.description = d->as_string()->get();
  }
  c.params_path = resolve_path(path, tomlcheck::require_string(path, root, "", "params"));
  if (root.get("bounds"))
    c.bounds_path = resolve_path(path, tomlcheck::require_string(path, root, "", "bounds"));
  c.seed = static_cast<std::uint64_t>(count(path, root, "", "seed", 0));
  c.runs = static_cast<long>(count(path, root, "", "runs", 1));
  c.t_end = positive(path, root, "", "t_end");
  c.tail = positive(path, root, "", "tail");
  if (!(c.tail < c.t_end)) fail(path, "tail", "must be shorter than t_end");

  const toml::table& pl = tomlcheck::require_table(path, root, "", "plant");
  tomlcheck::reject_unknown(path, pl, "plant", {"friction_k", "tau_max"});
  c.friction_k = nonneg(path, pl, "plant", "friction_k");
  if (pl.get("tau_max")) c.control.tau_max = positive(path, pl, "plant", "tau_max");
  parse_controller(path, root, c.control);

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
  tomlcheck::reject_unknown(path, rf, "reference",
                            {"pieces", "piece_duration", "u_r_max", "u_r3_max", "eta_star_max",
                             "kinds"});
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
    r.weights[k] = kt.get(kRefKindNames[k])
                       ? nonneg(path, kt, "reference.kinds", kRefKindNames[k])
                       : 0.0;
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

  c.params = load_params(c.params_path);
  apply_params(c.params, c.control);
  std::string hashed = std::string(kFormat) + "\n" + slurp(path) + "\n" + slurp(c.params_path);
  if (!c.bounds_path.empty()) {
    const bounds::BoundsInput b = bounds::load_bounds_input(c.bounds_path);
    check_against_bounds(c, b);
    hashed += "\n" + slurp(c.bounds_path);
  }
  c.hash = fnv1a(hashed);
  return c;
}

Predicted predicted_from(const bounds::BoundsResult& r, bool nominal) {
  namespace bn = boost::numeric;
  Predicted p;
  p.regime = r.proven ? "proven" : "outside";
  p.factor = bn::lower(r.factor);
  p.upper = {bn::upper(r.limsup_x4), bn::upper(r.limsup_x5), kInf, kInf};
  p.claimed = {nominal, nominal, false, false};
  if (r.proven) {
    p.upper[2] = bn::upper(r.limsup_z_g);
    p.upper[3] = bn::upper(r.limsup_g_fg);  // |g̃| ≤ |z_g| + sup|f_g| (15)
    p.claimed[2] = p.claimed[3] = nominal;
  }
  return p;
}

Predicted predict(const Campaign& c, int threads) {
  Predicted none;
  none.upper.fill(kInf);
  if (c.bounds_path.empty()) return none;
  const bounds::BoundsInput in = bounds::load_bounds_input(c.bounds_path);
  certify::CertifyOptions co;
  co.constants = true;
  co.threads = threads;
  const certify::CertifyResult cr = certify::certify(c.params, co);
  if (cr.verdict != certify::Verdict::kCertified)
    fail(c.source, "params",
         std::string("hypothesis 1 of Prop. 4.1 is ") + certify::to_string(cr.verdict) +
             " for " + c.params_path + ": no Appendix bounds");
  const bounds::CertifiedConstants k = certify::appendix_constants(cr, c.params);
  return predicted_from(bounds::compute(k, in), c.nominal());
}

RunSpec draw_run(const Campaign& c, long index) {
  RunSpec r;
  r.index = index;
  r.seed = run_seed(c.seed, static_cast<std::uint64_t>(index));
  std::mt19937_64 gen(r.seed);
  auto u = [&] { return unit_uniform(gen()); };
  for (std::size_t i = 0; i < r.initial.size(); ++i) r.initial[i] = c.initial[i].at(u());
  const ReferenceSpec& rs = c.reference;
  const double wsum = rs.weights[0] + rs.weights[1] + rs.weights[2] + rs.weights[3];
  const double reg = c.control.eta_reg;
  double t0 = 0;
  for (int k = 0; k <= rs.pieces; ++k) {
    const bool last = k == rs.pieces;
    // Fixed draw count per piece (kind, duration, three components), whatever the kind.
    const double uk = u() * wsum, ud = u();
    const double a = 2 * u() - 1, b = 2 * u() - 1, w = 2 * u() - 1;
    std::size_t kind = 0;
    double acc = 0;
    for (std::size_t j = 0; j < 4; ++j) {
      if (!(rs.weights[j] > 0)) continue;
      kind = j;  // the last positive weight also takes uk at the top edge (rounding)
      acc += rs.weights[j];
      if (uk < acc) break;
    }
    double u1 = 0, u2 = 0, u3 = 0;
    const double M = rs.u_r_max;
    switch (static_cast<RefKind>(kind)) {
      case RefKind::kFixed: break;
      case RefKind::kRotation: u3 = rs.u_r3_max * w; break;
      case RefKind::kFeasible: u1 = M * a; u3 = rs.u_r3_max * w; break;
      case RefKind::kInfeasible: {
        u1 = M * a;
        u2 = M * b;
        const double n = std::hypot(u1, u2);
        if (n > M) { u1 *= M / n; u2 *= M / n; }
        u3 = rs.u_r3_max * w;
        break;
      }
    }
    // |u_r| ≤ M, and |η*| = |u3 u1|/(u1² + reg) ≤ eta_star_max: clip u3.
    double u3_max = std::sqrt(std::max(0.0, M * M - u1 * u1 - u2 * u2));
    if (u1 != 0) u3_max = std::min(u3_max, rs.eta_star_max * (u1 * u1 + reg) / std::fabs(u1));
    u3 = std::clamp(u3, -u3_max, u3_max);
    RefPiece p;
    p.t0 = t0;
    p.t1 = last ? c.t_end : t0 + rs.piece_duration.at(ud);
    for (int j = 0; j < 3; ++j) {
      const double v = j == 0 ? u1 : j == 1 ? u2 : u3;
      if (v != 0) p.u[std::size_t(j)].push_back(RefTerm{v});
    }
    t0 = p.t1;
    r.pieces.push_back(p);
    r.kinds += kRefKindLetters[kind];
  }
  return r;
}

Scenario make_scenario(const Campaign& c, const RunSpec& r) {
  Scenario sc;
  sc.source = c.source + "#" + std::to_string(r.index);
  sc.params_path = c.params_path;
  sc.params = c.params;
  sc.reference.source = sc.source;
  sc.reference.pieces = r.pieces;
  sc.control = c.control;
  sc.plant = PlantKind::kNominal;
  sc.friction_k = c.friction_k;
  for (int i = 0; i < 7; ++i) sc.initial_physical(i) = r.initial[std::size_t(i)];
  const Vec7 x10 = to_model10(c.control.plant, sc.initial_physical);
  sc.initial.setZero();
  for (int i = 0; i < 7; ++i) sc.initial(i) = x10(i);
  sc.initial(idx::a1) = r.initial[7];
  sc.initial(idx::a2) = r.initial[8];
  sc.initial(idx::beta) = r.initial[9];
  sc.initial(idx::theta_bar) = r.initial[2];  // θ̄(0) = θ(0); η̄, η̄̇ at rest; g_r = 0
  sc.abs_tol = c.abs_tol;
  sc.rel_tol = c.rel_tol;
  sc.dt0 = c.dt0;
  sc.t_start = 0;
  sc.t_end = c.t_end;
  sc.sample = c.sample;
  return sc;
}

const char* to_string(RunStatus s) {
  switch (s) {
    case RunStatus::kOk: return "ok";
    case RunStatus::kBudget: return "budget";
    case RunStatus::kNonFinite: return "nonfinite";
  }
  return "?";
}

bool RunRecord::operator==(const RunRecord& o) const {
  for (int q = 0; q < kQuantities; ++q) {
    const double a = observed[std::size_t(q)], b = o.observed[std::size_t(q)];
    if (!(a == b || (std::isnan(a) && std::isnan(b)))) return false;
  }
  return index == o.index && seed == o.seed && status == o.status && steps == o.steps &&
         t_reached == o.t_reached && kinds == o.kinds;
}

std::optional<RunRecord> run_one(const Campaign& c, long index, const RunHooks& hooks,
                                 const std::atomic<bool>* cancel) {
  const RunSpec spec = draw_run(c, index);
  Scenario sc = make_scenario(c, spec);
  if (hooks.mutate_control) hooks.mutate_control(sc.control);
  SimOptions o;
  o.max_steps = c.max_steps;
  o.cancel = cancel;
  o.record_from = c.t_end - c.tail;
  const SimResult res = simulate(sc, o);
  if (res.stats.stopped && cancel && cancel->load()) return std::nullopt;
  RunRecord r;
  r.index = index;
  r.seed = spec.seed;
  r.kinds = spec.kinds;
  r.steps = res.stats.steps;
  r.t_reached = res.t_final;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  r.observed.fill(nan);
  bool finite = true;
  for (int i = 0; i < kStateDim; ++i) finite = finite && std::isfinite(res.final_y[std::size_t(i)]);
  if (!finite) {
    r.status = RunStatus::kNonFinite;
    return r;
  }
  if (res.stats.stopped) {
    r.status = RunStatus::kBudget;
    return r;
  }
  std::array<double, kQuantities> m{0, 0, 0, 0};
  const double t_tail = c.t_end - c.tail;
  for (const Sample& s : res.samples) {
    if (s.t < t_tail) continue;
    const std::array<double, kQuantities> v = {std::fabs(s.s(idx::x4) - s.x_star(0)),
                                               std::fabs(s.s(idx::x5) - s.x_star(1)),
                                               s.z_g.norm(), s.g_tilde.norm()};
    for (std::size_t q = 0; q < v.size(); ++q) {
      if (!std::isfinite(v[q])) finite = false;
      m[q] = std::max(m[q], v[q]);
    }
  }
  if (!finite) {
    r.status = RunStatus::kNonFinite;
    return r;
  }
  r.observed = m;
  return r;
}

bool exceeds(double observed, double upper) {
  return observed > upper + kSlackRel * upper + kSlackAbs;
}

bool violates(const RunRecord& r, const Predicted& p) {
  for (std::size_t q = 0; q < kQuantities; ++q) {
    if (!p.claimed[q]) continue;
    if (r.status == RunStatus::kNonFinite) return true;
    if (r.status == RunStatus::kOk && exceeds(r.observed[q], p.upper[q])) return true;
  }
  return false;
}

std::pair<long, long> shard_range(long runs, int shard_i, int shard_n) {
  const long n = shard_n;
  return {(shard_i - 1) * runs / n, shard_i * runs / n};
}

// ---- result files -------------------------------------------------------------------------

namespace {

nlohmann::ordered_json num_or_null(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}

std::string with_checksum(const std::string& body) {
  return body + " #" + hex64(fnv1a(body)) + "\n";
}

// The body of a line whose checksum is right, or nullopt.
std::optional<std::string> checked_body(const std::string& line) {
  const std::size_t k = line.rfind(" #");
  if (k == std::string::npos || line.size() != k + 2 + 16) return std::nullopt;
  const std::string body = line.substr(0, k);
  if (hex64(fnv1a(body)) != line.substr(k + 2)) return std::nullopt;
  return body;
}

std::string hexfloat(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%a", x);
  return b;
}

[[noreturn]] void bad_line(const std::string& file, std::size_t line, const std::string& what) {
  throw InputError(file + ": line " + std::to_string(line) + ": " + what);
}

}  // namespace

nlohmann::ordered_json campaign_meta(const Campaign& c, const Predicted& p) {
  nlohmann::ordered_json m;
  m["campaign"] = c.source;
  m["description"] = c.description;
  m["hash"] = hex64(c.hash);
  m["params"] = c.params_path;
  m["bounds"] = c.bounds_path.empty() ? nlohmann::ordered_json(nullptr)
                                      : nlohmann::ordered_json(c.bounds_path);
  m["seed"] = c.seed;
  m["runs"] = c.runs;
  m["t_end"] = c.t_end;
  m["tail"] = c.tail;
  m["nominal"] = c.nominal();
  m["friction_k"] = c.friction_k;
  m["tau_max"] = num_or_null(c.control.tau_max);
  m["regime"] = p.regime;
  m["factor_lower"] = p.factor;
  nlohmann::ordered_json pr;
  for (std::size_t q = 0; q < kQuantities; ++q)
    pr[kQuantityNames[q]] = {{"upper", num_or_null(p.upper[q])}, {"claimed", p.claimed[q]}};
  m["predicted"] = pr;
  return m;
}

Predicted predicted_from_meta(const nlohmann::ordered_json& meta) {
  Predicted p;
  p.regime = meta.at("regime").get<std::string>();
  p.factor = meta.at("factor_lower").get<double>();
  for (std::size_t q = 0; q < kQuantities; ++q) {
    const auto& e = meta.at("predicted").at(kQuantityNames[q]);
    p.upper[q] = e.at("upper").is_null() ? kInf : e.at("upper").get<double>();
    p.claimed[q] = e.at("claimed").get<bool>();
  }
  return p;
}

std::string header_lines(std::uint64_t hash, long runs, const nlohmann::ordered_json& meta,
                         int shard_i, int shard_n) {
  const std::string h = std::string(kFormat) + " hash=" + hex64(hash) +
                        " runs=" + std::to_string(runs) + " shard=" + std::to_string(shard_i) +
                        "/" + std::to_string(shard_n);
  return with_checksum(h) + with_checksum("M " + meta.dump());
}

std::string format_record(const RunRecord& r) {
  std::ostringstream b;
  b << "R " << r.index << ' ' << hex64(r.seed) << ' ' << to_string(r.status);
  for (double x : r.observed) b << ' ' << hexfloat(x);
  b << ' ' << r.steps << ' ' << hexfloat(r.t_reached) << ' ' << r.kinds;
  return with_checksum(b.str());
}

RecordFile read_record_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path + ": (file): cannot read");
  std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  std::vector<std::string> lines;
  std::size_t pos = 0;
  bool unterminated = false;
  while (pos < text.size()) {
    const std::size_t e = text.find('\n', pos);
    if (e == std::string::npos) {
      lines.push_back(text.substr(pos));
      unterminated = true;
      break;
    }
    lines.push_back(text.substr(pos, e - pos));
    pos = e + 1;
  }
  RecordFile rf;
  if (lines.size() < 2) bad_line(path, lines.size() + 1, "missing header (not a result file)");
  const auto h = checked_body(lines[0]);
  unsigned long long hash = 0;
  long runs = 0;
  int si = 0, sn = 0;
  char fmt[64];
  if (!h || std::sscanf(h->c_str(), "%63s hash=%llx runs=%ld shard=%d/%d", fmt, &hash, &runs, &si,
                        &sn) != 5 ||
      std::string(fmt) != kFormat)
    bad_line(path, 1, "not a skateproof montecarlo result file (or a damaged header)");
  rf.hash = hash;
  rf.runs = runs;
  rf.shard_i = si;
  rf.shard_n = sn;
  const auto m = checked_body(lines[1]);
  if (!m || m->rfind("M ", 0) != 0) bad_line(path, 2, "damaged meta line");
  rf.meta = nlohmann::ordered_json::parse(m->substr(2));
  const auto [lo, hi] = shard_range(runs, si, sn);
  std::vector<bool> seen(static_cast<std::size_t>(std::max(0L, hi - lo)), false);
  for (std::size_t i = 2; i < lines.size(); ++i) {
    const bool last = i + 1 == lines.size();
    const auto body = checked_body(lines[i]);
    if (!body || (last && unterminated)) {
      if (last) {  // a kill during the last write
        rf.torn_tail = true;
        break;
      }
      bad_line(path, i + 1, "damaged record (checksum); only the last line may be torn");
    }
    std::istringstream is(*body);
    std::string tag, seed, status, x[kQuantities], treached;
    RunRecord r;
    is >> tag >> r.index >> seed >> status;
    for (auto& s : x) is >> s;
    is >> r.steps >> treached >> r.kinds;
    if (!is || tag != "R") bad_line(path, i + 1, "malformed record");
    r.seed = std::strtoull(seed.c_str(), nullptr, 16);
    if (status == "ok") r.status = RunStatus::kOk;
    else if (status == "budget") r.status = RunStatus::kBudget;
    else if (status == "nonfinite") r.status = RunStatus::kNonFinite;
    else bad_line(path, i + 1, "unknown run status '" + status + "'");
    for (std::size_t q = 0; q < kQuantities; ++q) r.observed[q] = std::strtod(x[q].c_str(), nullptr);
    r.t_reached = std::strtod(treached.c_str(), nullptr);
    if (r.index < lo || r.index >= hi)
      bad_line(path, i + 1, "run " + std::to_string(r.index) + " is outside shard " +
                                std::to_string(si) + "/" + std::to_string(sn));
    if (seen[std::size_t(r.index - lo)])
      bad_line(path, i + 1, "run " + std::to_string(r.index) + " recorded twice");
    seen[std::size_t(r.index - lo)] = true;
    rf.records.push_back(r);
  }
  return rf;
}

namespace {

// Nearest-rank quantile of sorted values.
double quantile(const std::vector<double>& v, double p) {
  return v[static_cast<std::size_t>(std::floor(p * double(v.size() - 1)))];
}

constexpr int kBins = 20;

// Histogram range: [0, max(1, largest)] for ratios, [0, largest] for raw values.
nlohmann::ordered_json histogram(const std::vector<double>& v, bool ratio) {
  double top = v.empty() ? 1.0 : v.back();
  if (ratio) top = std::max(1.0, top);
  if (!(top > 0)) top = 1.0;
  std::vector<long> counts(kBins, 0);
  for (double x : v) ++counts[std::size_t(std::min(kBins - 1, int(x / top * kBins)))];
  return {{"lo", 0.0}, {"hi", top}, {"counts", counts}};
}

}  // namespace

nlohmann::ordered_json summarize(const nlohmann::ordered_json& meta,
                                 std::vector<RunRecord> records) {
  std::sort(records.begin(), records.end(),
            [](const RunRecord& a, const RunRecord& b) { return a.index < b.index; });
  const Predicted p = predicted_from_meta(meta);
  nlohmann::ordered_json s;
  s["campaign"] = meta.at("campaign");
  s["description"] = meta.at("description");
  s["hash"] = meta.at("hash");
  s["params"] = meta.at("params");
  s["bounds"] = meta.at("bounds");
  s["regime"] = meta.at("regime");
  s["factor_lower"] = meta.at("factor_lower");
  s["nominal"] = meta.at("nominal");
  s["runs"] = meta.at("runs");
  const long total = meta.at("runs").get<long>();
  long ok = 0, budget = 0, nonfinite = 0;
  for (const RunRecord& r : records) {
    ok += r.status == RunStatus::kOk;
    budget += r.status == RunStatus::kBudget;
    nonfinite += r.status == RunStatus::kNonFinite;
  }
  s["finished"] = static_cast<long>(records.size());
  s["complete"] = static_cast<long>(records.size()) == total;
  s["ok"] = ok;
  s["budget_exhausted"] = budget;
  s["nonfinite"] = nonfinite;
  nlohmann::ordered_json viol = nlohmann::ordered_json::array();
  for (const RunRecord& r : records)
    if (violates(r, p)) {
      nlohmann::ordered_json v;
      v["run"] = r.index;
      v["seed"] = hex64(r.seed);
      v["status"] = to_string(r.status);
      v["kinds"] = r.kinds;
      for (std::size_t q = 0; q < kQuantities; ++q)
        if (p.claimed[q]) v[kQuantityNames[q]] = num_or_null(r.observed[q]);
      viol.push_back(v);
    }
  s["violations"] = static_cast<long>(viol.size());
  s["violating_runs"] = viol;
  nlohmann::ordered_json qs;
  for (std::size_t q = 0; q < kQuantities; ++q) {
    std::vector<double> v;
    for (const RunRecord& r : records)
      if (r.status == RunStatus::kOk) v.push_back(r.observed[q]);
    std::sort(v.begin(), v.end());
    nlohmann::ordered_json e;
    const bool has = std::isfinite(p.upper[q]);
    e["predicted_upper"] = num_or_null(p.upper[q]);
    e["claimed"] = p.claimed[q];
    long exc = 0;
    for (double x : v) exc += has && exceeds(x, p.upper[q]);
    e["exceedances"] = exc;
    if (!v.empty()) {
      double sum = 0;
      for (double x : v) sum += x;  // ascending order: deterministic
      e["observed"] = {{"min", v.front()}, {"p50", quantile(v, 0.5)}, {"p90", quantile(v, 0.9)},
                       {"p99", quantile(v, 0.99)}, {"max", v.back()},
                       {"mean", sum / double(v.size())}};
      if (has) {
        std::vector<double> rt;
        for (double x : v) rt.push_back(x / p.upper[q]);
        e["ratio_observed_over_predicted"] = {{"p50", quantile(rt, 0.5)},
                                              {"p90", quantile(rt, 0.9)},
                                              {"max", rt.back()}};
        e["histogram_ratio"] = histogram(rt, true);
      } else {
        e["ratio_observed_over_predicted"] = nullptr;
        e["histogram_observed"] = histogram(v, false);
      }
    } else {
      e["observed"] = nullptr;
      e["ratio_observed_over_predicted"] = nullptr;
    }
    qs[kQuantityNames[q]] = e;
  }
  s["quantities"] = qs;
  return s;
}

namespace {

void write_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f << text;
    f.flush();
    if (!f) throw std::runtime_error("cannot write " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace

bool write_outputs(const std::string& dir, const nlohmann::ordered_json& meta,
                   const std::vector<RunRecord>& records, const nlohmann::ordered_json& summary) {
  const Predicted p = predicted_from_meta(meta);
  std::vector<RunRecord> rs = records;
  std::sort(rs.begin(), rs.end(),
            [](const RunRecord& a, const RunRecord& b) { return a.index < b.index; });
  std::ostringstream csv;
  csv << "run,seed,status,kinds,steps,t_reached";
  for (const char* n : kQuantityNames) csv << ',' << n;
  for (const char* n : kQuantityNames) csv << ",ratio_" << n;
  csv << ",violation\n";
  csv.precision(17);
  for (const RunRecord& r : rs) {
    csv << r.index << ',' << hex64(r.seed) << ',' << to_string(r.status) << ',' << r.kinds << ','
        << r.steps << ',' << r.t_reached;
    for (double x : r.observed) csv << ',' << x;
    for (std::size_t q = 0; q < kQuantities; ++q) {
      csv << ',';
      if (std::isfinite(p.upper[q]) && r.status == RunStatus::kOk)
        csv << r.observed[q] / p.upper[q];
    }
    csv << ',' << (violates(r, p) ? 1 : 0) << '\n';
  }
  write_atomically(dir + "/runs.csv", csv.str());
  write_atomically(dir + "/summary.json", summary.dump(2) + "\n");

  // Histograms from the summary's bins (ratio observed/predicted where a bound exists).
  std::ostringstream dat, gp;
  gp << "# gnuplot script written by skateproof montecarlo; run from this folder.\n"
     << "set style fill solid 0.6 border -1\nset grid\nset termoption noenhanced\n";
  int block = 0;
  for (std::size_t q = 0; q < kQuantities; ++q) {
    const auto& e = summary.at("quantities").at(kQuantityNames[q]);
    const bool ratio = e.contains("histogram_ratio");
    if (!ratio && !e.contains("histogram_observed")) continue;
    const auto& h = ratio ? e.at("histogram_ratio") : e.at("histogram_observed");
    const double hi = h.at("hi").get<double>();
    const auto counts = h.at("counts").get<std::vector<long>>();
    dat << "# " << kQuantityNames[q] << "\n";
    for (std::size_t b = 0; b < counts.size(); ++b)
      dat << (double(b) + 0.5) * hi / double(counts.size()) << ' ' << counts[b] << '\n';
    dat << "\n\n";
    for (const char* term : {"pngcairo size 800,500", "svg size 800,500"}) {
      const bool png = term[0] == 'p';
      gp << "set terminal " << term << "\nset output 'hist_" << kQuantityNames[q]
         << (png ? ".png" : ".svg") << "'\nset title '" << kQuantityNames[q] << ": "
         << summary.at("ok").get<long>() << " runs, " << meta.at("regime").get<std::string>()
         << " regime' noenhanced\nset xrange [0:*]\nset xlabel '"
         << (ratio ? std::string("tail max / predicted limsup bound")
                   : std::string("tail max (no bound predicted)"))
         << "'\nset ylabel 'runs'\nset boxwidth " << hi / double(counts.size()) * 0.9 << "\n"
         << (ratio ? "set arrow 1 from 1, graph 0 to 1, graph 1 nohead lc rgb 'red' lw 2\n"
                   : "unset arrow 1\n")
         << "plot 'histograms.dat' index " << block << " using 1:2 with boxes notitle\nunset output\n";
    }
    ++block;
  }
  write_atomically(dir + "/histograms.dat", dat.str());
  write_atomically(dir + "/histograms.gp", gp.str());
  if (block == 0) return true;
  const std::string cmd = "cd '" + dir + "' && gnuplot histograms.gp > /dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}

Merged merge_record_files(const std::vector<std::string>& paths) {
  Merged m;
  std::vector<std::string> owner;  // file of each run, for the overlap message
  std::string first_path;
  for (const std::string& path : paths) {
    RecordFile rf = read_record_file(path);
    if (rf.torn_tail)
      throw InputError(path + ": (file): last record torn (interrupted run): finish it with "
                              "`montecarlo --resume` first");
    if (first_path.empty()) {
      first_path = path;
      m.hash = rf.hash;
      m.runs = rf.runs;
      m.meta = rf.meta;
      owner.assign(std::size_t(rf.runs), "");
    } else if (rf.hash != m.hash || rf.runs != m.runs || rf.meta != m.meta) {
      throw InputError(path + ": hash: another campaign than " + first_path + " (" +
                       hex64(rf.hash) + " vs " + hex64(m.hash) + ")");
    }
    for (const RunRecord& r : rf.records) {
      std::string& w = owner[std::size_t(r.index)];
      if (!w.empty())
        throw InputError(path + ": shard: run " + std::to_string(r.index) + " is also in " + w +
                         " (overlapping shards)");
      w = path;
      m.records.push_back(r);
    }
  }
  if (paths.empty()) throw InputError("merge: SHARD: no shard given");
  long missing = 0, first_missing = -1;
  for (std::size_t i = 0; i < owner.size(); ++i)
    if (owner[i].empty()) {
      if (first_missing < 0) first_missing = long(i);
      ++missing;
    }
  if (missing > 0)
    throw InputError(first_path + ": shard: " + std::to_string(missing) + " of " +
                     std::to_string(m.runs) + " runs missing (first: run " +
                     std::to_string(first_missing) + "): a shard is absent or unfinished");
  std::sort(m.records.begin(), m.records.end(),
            [](const RunRecord& a, const RunRecord& b) { return a.index < b.index; });
  return m;
}

void write_merged_records(const std::string& out, const Merged& m) {
  const std::string rec = out + "/runs.rec";
  if (std::filesystem::exists(rec))
    throw InputError(rec + ": (file): exists; merge into an empty folder");
  std::string text = header_lines(m.hash, m.runs, m.meta, 1, 1);
  for (const RunRecord& r : m.records) text += format_record(r);
  write_atomically(rec, text);
}

namespace {
std::string fmt_g(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", x);
  return b;
}
}  // namespace

int print_summary(const nlohmann::ordered_json& s, std::ostream& os) {
  char line[256];
  os << "campaign " << s.at("campaign").get<std::string>() << " (hash "
     << s.at("hash").get<std::string>() << "): " << s.at("description").get<std::string>()
     << "\n";
  const std::string regime = s.at("regime").get<std::string>();
  os << "  bounds: "
     << (regime == "none" ? std::string("none predicted (no bounds file)")
                          : regime + " regime (eps_h_bar/eps_h >= " +
                                fmt_g(s.at("factor_lower").get<double>()) + ")")
     << (s.at("nominal").get<bool>() ? "" : "; friction or saturation: no bound claimed") << "\n";
  os << "  runs: " << s.at("finished").get<long>() << " of " << s.at("runs").get<long>()
     << " finished, " << s.at("ok").get<long>() << " ok, " << s.at("budget_exhausted").get<long>()
     << " stopped by the step budget, " << s.at("nonfinite").get<long>() << " non-finite\n";
  os << "  quantity   predicted  claimed  observed p50 / max      ratio p50 / max   exceed\n";
  for (const char* q : kQuantityNames) {
    const auto& e = s.at("quantities").at(q);
    const auto num = [](const nlohmann::ordered_json& j) {
      char b[32];
      if (j.is_null()) return std::string("-");
      std::snprintf(b, sizeof b, "%.4g", j.get<double>());
      return std::string(b);
    };
    const auto& ob = e.at("observed");
    const auto& rt = e.at("ratio_observed_over_predicted");
    std::snprintf(line, sizeof line, "  %-9s  %9s  %-7s  %9s / %-9s  %7s / %-7s  %ld\n", q,
                  num(e.at("predicted_upper")).c_str(), e.at("claimed").get<bool>() ? "yes" : "no",
                  ob.is_null() ? "-" : num(ob.at("p50")).c_str(),
                  ob.is_null() ? "-" : num(ob.at("max")).c_str(),
                  rt.is_null() ? "-" : num(rt.at("p50")).c_str(),
                  rt.is_null() ? "-" : num(rt.at("max")).c_str(), e.at("exceedances").get<long>());
    os << line;
  }
  const long v = s.at("violations").get<long>();
  for (const auto& r : s.at("violating_runs")) {
    os << "VIOLATION: run " << r.at("run").get<long>() << " seed " << r.at("seed").get<std::string>()
       << " (" << r.at("status").get<std::string>() << ", reference " << r.at("kinds").get<std::string>()
       << "):";
    for (const char* q : kQuantityNames)
      if (r.contains(q))
        os << " " << q << " = " << (r.at(q).is_null() ? std::string("nan") : std::to_string(r.at(q).get<double>()));
    os << "\n";
  }
  if (v > 0) {
    os << v << " run(s) violate a proven bound: a bug in the code or in the paper\n";
    return 1;
  }
  const long expected = s.contains("shard_runs") ? s.at("shard_runs").get<long>()
                                                 : s.at("runs").get<long>();
  if (s.at("finished").get<long>() < expected || s.at("budget_exhausted").get<long>() > 0 ||
      s.at("nonfinite").get<long>() > 0)
    return 3;
  return 0;
}

// ---- execution ----------------------------------------------------------------------------

ExecResult execute(const Campaign& c, const Predicted& p, const ExecOptions& o) {
  namespace fs = std::filesystem;
  if (o.shard_n < 1 || o.shard_i < 1 || o.shard_i > o.shard_n)
    throw InputError("--shard: " + std::to_string(o.shard_i) + "/" + std::to_string(o.shard_n) +
                     ": expected I/N with 1 <= I <= N");
  fs::create_directories(o.out);
  const std::string rec = o.out + "/runs.rec";
  const auto [lo, hi] = shard_range(c.runs, o.shard_i, o.shard_n);
  ExecResult res;
  res.slice_runs = hi - lo;
  std::vector<bool> done(std::size_t(hi - lo), false);
  const std::string header = header_lines(c.hash, c.runs, campaign_meta(c, p), o.shard_i, o.shard_n);
  if (fs::exists(rec)) {
    if (!o.resume)
      throw InputError(rec + ": (file): exists; use --resume to continue it, or another --out");
    const RecordFile rf = read_record_file(rec);
    if (rf.hash != c.hash || rf.runs != c.runs)
      throw InputError(rec + ": hash: written for another campaign (hash " + hex64(rf.hash) +
                       ", this one " + hex64(c.hash) + ")");
    if (rf.shard_i != o.shard_i || rf.shard_n != o.shard_n)
      throw InputError(rec + ": shard: written for shard " + std::to_string(rf.shard_i) + "/" +
                       std::to_string(rf.shard_n));
    for (const RunRecord& r : rf.records) done[std::size_t(r.index - lo)] = true;
    res.records = rf.records;
    res.resumed = static_cast<long>(rf.records.size());
    // Rewrite without the torn line (tmp + rename), then append.
    std::string text = header;
    for (const RunRecord& r : rf.records) text += format_record(r);
    write_atomically(rec, text);
  } else {
    write_atomically(rec, header);
  }
  std::vector<long> pending;
  for (long i = lo; i < hi; ++i)
    if (!done[std::size_t(i - lo)]) pending.push_back(i);

  std::ofstream out(rec, std::ios::binary | std::ios::app);
  std::mutex mu;
  long finished = res.resumed;
  std::atomic<bool> stop{false};
  auto body = [&](long i) {
    if (stop.load() || (o.cancel && o.cancel->load())) {
      stop = true;
      return;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const std::optional<RunRecord> r = run_one(c, i, o.hooks, o.cancel);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!r) {
      stop = true;
      return;
    }
    std::lock_guard<std::mutex> lock(mu);
    out << format_record(*r);
    out.flush();
    res.records.push_back(*r);
    ++finished;
    if (o.progress) o.progress(finished, res.slice_runs, secs);
  };
  {
    const int threads = o.threads > 0 ? o.threads
                                      : tbb::info::default_concurrency();
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism,
                           static_cast<std::size_t>(threads));
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, pending.size(), 1),
        [&](const tbb::blocked_range<std::size_t>& r) {
          for (std::size_t k = r.begin(); k != r.end(); ++k) body(pending[k]);
        },
        tbb::simple_partitioner());
  }
  res.interrupted = stop.load();
  std::sort(res.records.begin(), res.records.end(),
            [](const RunRecord& a, const RunRecord& b) { return a.index < b.index; });
  return res;
}

}  // namespace skateproof::campaign
