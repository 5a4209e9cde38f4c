#include "skateproof/campaign/validated.hpp"

#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "skateproof/io/decimal.hpp"
#include "skateproof/io/hash.hpp"
#include "skateproof/io/error.hpp"
#include "skateproof/validated/tail.hpp"
#include "skateproof/campaign/draw.hpp"

namespace skateproof::campaign {

namespace {

namespace v = skateproof::validated;
using Step = v::StepEnclosure<v::kLoopDim>;
constexpr double kNegInf = -std::numeric_limits<double>::infinity();

// A window piece whose enclosure is above a bound is bisected, at most this many times below
// a step (a piece of h/2^12), to tighten hi where the quantity nears its bound.
constexpr int kMaxDepth = 12;
// The bounds attained by construction (kAttained): x̃4 only.
constexpr std::array<bool, kQuantities> kAttainable = {true, false, false, false};

// Thrown out of validate_closed_loop's step callback to end the run (the reason is kept).
struct Abort {};

// Upper end of a − b and lower end of a − b, rounded outward.
double sub_up(double a, double b) { return (Interval(a) - Interval(b)).upper(); }
double sub_down(double a, double b) { return (Interval(a) - Interval(b)).lower(); }

// The window of one run: its bounds from |z_ξ(t1)| and |z_g(t1)|, and the enclosures of the
// tail maxima and excesses, piece by piece.
struct Judge {
  const sim::Scenario& sc;
  const Predicted& p;
  double t1 = 0;
  std::optional<WindowBound> wb;
  std::array<bool, kQuantities> judged{};
  ValidatedRun& out;

  std::array<Interval, kQuantities> bound(double t) const {
    const Interval tau = Interval(t) - Interval(t1);
    const Interval tau_c(std::max(0.0, tau.lower()), std::max(0.0, tau.upper()));
    return wb->at_on<Interval>(
        tau_c, [](const Interval& x) { return v::exp_neg(x); },
        [](const Interval& x) {
          return Interval(std::max(0.0, x.lower()), std::max(0.0, x.upper()));
        },
        Interval(0.0));
  }
  // A point time: the lower ends (lo).
  void point(const Step& e, const sim::Regime& r, double t) {
    const v::LoopQuantities lq = v::loop_quantities(sc, r, e.at(t), Interval(t));
    const std::array<Interval, kQuantities> b = bound(t);
    for (std::size_t q = 0; q < kQuantities; ++q) {
      auto& x = out.q[q];
      x.max_lo = std::max(x.max_lo, lq.q[q].lower());
      if (judged[q]) x.excess_lo = std::max(x.excess_lo, sub_down(lq.q[q].lower(), b[q].upper()));
    }
  }
  // The piece [ta, tb] of step e: hi, bisected while a bound not yet violated is exceeded.
  void piece(const Step& e, const sim::Regime& r, double ta, double tb, int depth) {
    point(e, r, ta);
    const v::LoopQuantities lq = v::loop_quantities(sc, r, e.over(ta, tb), Interval(ta, tb));
    const std::array<Interval, kQuantities> b = bound(tb);  // the bounds decrease in t
    std::array<double, kQuantities> ex{};
    bool refine = false;
    for (std::size_t q = 0; q < kQuantities; ++q) {
      if (!judged[q]) continue;
      ex[q] = sub_up(lq.q[q].upper(), b[q].lower());
      refine = refine || (ex[q] > 0 && !(out.q[q].excess_lo > 0));
    }
    const double mid = 0.5 * (ta + tb);
    if (refine && depth < kMaxDepth && ta < mid && mid < tb) {
      piece(e, r, ta, mid, depth + 1);
      piece(e, r, mid, tb, depth + 1);
      return;
    }
    ++out.pieces;
    for (std::size_t q = 0; q < kQuantities; ++q) {
      auto& x = out.q[q];
      x.max_hi = std::max(x.max_hi, lq.q[q].upper());
      if (judged[q]) x.excess_hi = std::max(x.excess_hi, ex[q]);
    }
  }
  void step(const Step& e) {
    if (e.t1 < t1) return;
    const sim::Regime r = sim::regime_between(sc, e.t0, e.t1, Saturation::kOff);
    if (!wb) {  // the window starts inside (or at the end of) this step
      const v::LoopQuantities lq = v::loop_quantities(sc, r, e.at(t1), Interval(t1));
      out.delta_hi = lq.z_xi.upper();
      out.z_g_t1_hi = lq.q[2].upper();
      wb = window_bound(p, out.delta_hi, out.z_g_t1_hi);
      for (std::size_t q = 0; q < kQuantities; ++q) {
        judged[q] = wb->any && p.claimed[q] && (q < 2 || wb->z_claim);
        out.q[q].excess_lo = out.q[q].excess_hi = kNegInf;
      }
    }
    piece(e, r, std::max(e.t0, t1), e.t1, 0);
    point(e, r, e.t1);
  }
};

}  // namespace

const char* to_string(ValidatedVerdict x) {
  switch (x) {
    case ValidatedVerdict::kNotClaimed:
      return "not_claimed";
    case ValidatedVerdict::kHolds:
      return "holds";
    case ValidatedVerdict::kAttained:
      return "attained";
    case ValidatedVerdict::kViolated:
      return "violated";
    case ValidatedVerdict::kUnresolved:
      return "unresolved";
  }
  return "?";
}

ValidatedVerdict validated_verdict(bool claimed, bool judged, bool complete, bool attainable,
                                   double excess_lo, double excess_hi) {
  if (!claimed) return ValidatedVerdict::kNotClaimed;
  if (judged && excess_lo > 0) return ValidatedVerdict::kViolated;  // even on a partial window
  if (!complete || !judged) return ValidatedVerdict::kUnresolved;
  if (excess_hi <= 0) return ValidatedVerdict::kHolds;
  if (attainable && excess_hi > 0) return ValidatedVerdict::kAttained;  // w = excess_hi, proven
  return ValidatedVerdict::kUnresolved;                                 // NaN included
}

std::vector<long> validated_choice(const Campaign& c, long n) {
  if (n < 0 || n > c.runs)
    throw InputError("--validated: " + std::to_string(n) + ": must be in [0, " +
                     std::to_string(c.runs) + "] (the campaign's runs)");
  std::vector<long> r(static_cast<std::size_t>(n));
  for (long i = 0; i < n; ++i) r[std::size_t(i)] = i;
  return r;
}

ValidatedRun validate_run(const Campaign& c, long index, const Predicted& p, const RunHooks& hooks,
                          const ValidatedOptions& o) {
  const auto clock0 = std::chrono::steady_clock::now();
  const RunSpec spec = draw_run(c, index);
  sim::Scenario sc = make_scenario(c, spec);
  if (hooks.mutate_control) hooks.mutate_control(sc.control);
  ValidatedRun out;
  out.index = index;
  out.seed = spec.seed;
  Judge judge{sc, p, c.t_end - c.tail, std::nullopt, {}, out};
  v::Options vo = v::loop_options();  // those of `simulate --validated`
  if (o.max_steps > 0) vo.max_steps = o.max_steps;
  std::string failure;
  double t_last = sc.t_start;
  try {
    const v::LoopRun lr = v::validate_closed_loop(sc, c.t_end, vo, [&](const Step& e) {
      if (o.cancel && o.cancel->load()) {
        failure = "interrupted";
        throw Abort{};
      }
      try {
        judge.step(e);
      } catch (const std::exception& x) {
        failure = std::string("interval evaluation of the quantities failed: ") + x.what();
        throw Abort{};
      }
      t_last = e.t1;
    });
    out.complete = lr.complete;
    out.t_reached = lr.t_reached;
    out.stop_reason = lr.stop_reason;
    out.steps = lr.n_steps;
    out.max_width = lr.final.max_width();
  } catch (const Abort&) {
    out.t_reached = t_last;
    out.stop_reason = failure;
  } catch (const std::invalid_argument& x) {  // not the Appendix's loop (validated::unsupported)
    out.stop_reason = x.what();
  }
  const std::string horizon =
      " (validated horizon " + io::lower(out.t_reached, 6) + " of " + io::shortest(c.t_end) + " s)";
  for (std::size_t q = 0; q < kQuantities; ++q) {
    ValidatedQuantity& x = out.q[q];
    x.verdict = validated_verdict(p.claimed[q] && p.sharp, judge.judged[q], out.complete,
                                  kAttainable[q], x.excess_lo, x.excess_hi);
    if (x.verdict != ValidatedVerdict::kUnresolved) continue;
    if (!out.complete)
      x.reason = "the validated run stopped: " + out.stop_reason + horizon;
    else if (!judge.judged[q])
      x.reason = "precondition not proven: kappa (|eps5| + delta) < 1 with delta = |z_xi(t1)| <= " +
                 io::upper(out.delta_hi, 4);
    else
      x.reason = "the enclosure is above the bound by up to " + io::upper(x.excess_hi, 3) +
                 " and the bound is not attained by construction";
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock0).count();
  return out;
}

std::vector<ValidatedRun> validate_runs(const Campaign& c, const std::vector<long>& indices,
                                        const Predicted& p, const RunHooks& hooks,
                                        const ValidatedOptions& o) {
  std::vector<ValidatedRun> out(indices.size());
  const int threads = o.threads > 0 ? o.threads : tbb::info::default_concurrency();
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, indices.size(), 1),
      [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i < r.end(); ++i)
          out[i] = validate_run(c, indices[i], p, hooks, o);
      },
      tbb::simple_partitioner());
  return out;
}

nlohmann::ordered_json validated_summary(const std::vector<ValidatedRun>& runs,
                                         const Predicted& p) {
  using J = nlohmann::ordered_json;
  J s;
  s["rule"] = "the first N run indices";
  s["runs"] = runs.size();
  long complete = 0;
  for (const ValidatedRun& r : runs) complete += r.complete ? 1 : 0;
  s["complete"] = complete;
  s["integrator"] = v::describe(v::loop_options());
  J qs = J::object();
  for (std::size_t q = 0; q < kQuantities; ++q) {
    J e;
    e["claimed"] = bool(p.claimed[q] && p.sharp);
    e["attainable"] = kAttainable[q];
    long n[5] = {0, 0, 0, 0, 0};
    double w = 0;
    J bad = J::array();
    for (const ValidatedRun& r : runs) {
      const ValidatedVerdict x = r.q[q].verdict;
      ++n[int(x)];
      if (x == ValidatedVerdict::kAttained) w = std::max(w, r.q[q].excess_hi);
      if (x == ValidatedVerdict::kViolated || x == ValidatedVerdict::kUnresolved)
        bad.push_back(r.index);
    }
    e["holds"] = n[int(ValidatedVerdict::kHolds)];
    e["attained"] = n[int(ValidatedVerdict::kAttained)];
    e["attained_width"] = w;
    e["violated"] = n[int(ValidatedVerdict::kViolated)];
    e["unresolved"] = n[int(ValidatedVerdict::kUnresolved)];
    e["violated_or_unresolved_runs"] = bad;
    qs[kQuantityNames[q]] = e;
  }
  s["quantities"] = qs;
  J per = J::array();
  for (const ValidatedRun& r : runs) {
    J e;
    e["run"] = r.index;
    e["seed"] = io::hex64(r.seed);
    e["complete"] = r.complete;
    e["t_reached"] = r.t_reached;
    if (!r.complete) e["stop_reason"] = r.stop_reason;
    e["steps"] = r.steps;
    e["pieces"] = r.pieces;
    e["width_at_end"] = r.max_width;
    e["z_xi_t1_upper"] = r.delta_hi;
    e["z_g_t1_upper"] = r.z_g_t1_hi;
    J rq = J::object();
    for (std::size_t q = 0; q < kQuantities; ++q) {
      const ValidatedQuantity& x = r.q[q];
      J k;
      k["verdict"] = to_string(x.verdict);
      k["tail_max"] = J::array({x.max_lo, x.max_hi});
      if (x.verdict != ValidatedVerdict::kNotClaimed && std::isfinite(x.excess_hi))
        k["excess"] = J::array({x.excess_lo, x.excess_hi});
      if (!x.reason.empty()) k["reason"] = x.reason;
      rq[kQuantityNames[q]] = k;
    }
    e["quantities"] = rq;
    per.push_back(e);
  }
  s["per_run"] = per;
  return s;
}

int print_validated(const nlohmann::ordered_json& s, std::ostream& os) {
  const long n = s.at("runs").get<long>();
  os << "validated: " << n << " run(s) (" << s.at("rule").get<std::string>() << "), "
     << s.at("complete").get<long>() << " enclosed to t_end\n";
  bool violated = false, unresolved = false;
  for (const char* q : kQuantityNames) {
    const auto& e = s.at("quantities").at(q);
    if (!e.at("claimed").get<bool>()) {
      os << "  " << q << ": not claimed\n";
      continue;
    }
    const long a = e.at("attained").get<long>(), vi = e.at("violated").get<long>(),
               un = e.at("unresolved").get<long>();
    os << "  " << q << ": " << e.at("holds").get<long>() << " holds";
    if (e.at("attainable").get<bool>())
      os << ", " << a << " attained within w"
         << (a > 0 ? " <= " + io::upper(e.at("attained_width").get<double>(), 3) : "");
    os << ", " << vi << " violated, " << un << " unresolved\n";
    violated = violated || vi > 0;
    unresolved = unresolved || un > 0;
  }
  for (const auto& r : s.at("per_run")) {
    const std::string head = "run " + std::to_string(r.at("run").get<long>()) + " seed " +
                             r.at("seed").get<std::string>();
    for (const char* q : kQuantityNames) {
      const auto& k = r.at("quantities").at(q);
      const std::string verdict = k.at("verdict").get<std::string>();
      const auto& tm = k.at("tail_max");
      const std::string range = "tail max in [" + io::lower(tm.at(0).get<double>(), 6) + ", " +
                                io::upper(tm.at(1).get<double>(), 6) + "]";
      if (verdict == "violated")
        os << "VALIDATED VIOLATION: " << head << ": " << q << " above its bound by at least "
           << io::lower(k.at("excess").at(0).get<double>(), 3) << " (" << range
           << "): a proven counterexample\n";
      else if (verdict == "unresolved")
        os << "VALIDATED UNRESOLVED: " << head << ": " << q << ": "
           << k.at("reason").get<std::string>() << "\n";
    }
  }
  return violated ? 1 : unresolved ? 3 : 0;
}

}  // namespace skateproof::campaign
