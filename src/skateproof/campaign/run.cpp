#include "skateproof/campaign/run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "skateproof/sim/closed_loop.hpp"
#include "skateproof/campaign/draw.hpp"
#include "skateproof/campaign/predict.hpp"

namespace skateproof::campaign {

const char* to_string(RunStatus s) {
  switch (s) {
    case RunStatus::kOk:
      return "ok";
    case RunStatus::kBudget:
      return "budget";
    case RunStatus::kNonFinite:
      return "nonfinite";
  }
  return "?";
}

bool RunRecord::operator==(const RunRecord& o) const {
  for (int q = 0; q < kQuantities; ++q) {
    const double a = observed[std::size_t(q)], b = o.observed[std::size_t(q)];
    if (!(a == b || (std::isnan(a) && std::isnan(b)))) return false;
    const double u = window_ratio[std::size_t(q)], w = o.window_ratio[std::size_t(q)];
    if (!(u == w || (std::isnan(u) && std::isnan(w)))) return false;
  }
  for (int q = 0; q < kQuantities; ++q) {
    const double a = referee_ratio[std::size_t(q)], b = o.referee_ratio[std::size_t(q)];
    const double u = referee_error[std::size_t(q)], w = o.referee_error[std::size_t(q)];
    if (!(a == b || (std::isnan(a) && std::isnan(b)))) return false;
    if (!(u == w || (std::isnan(u) && std::isnan(w)))) return false;
  }
  return index == o.index && seed == o.seed && status == o.status && steps == o.steps &&
         t_reached == o.t_reached && kinds == o.kinds && window_violations == o.window_violations &&
         z_g_t1 == o.z_g_t1 && z_xi_t1 == o.z_xi_t1 && referee_levels == o.referee_levels &&
         referee_steps == o.referee_steps && referee_status == o.referee_status &&
         verdict == o.verdict;
}

std::array<double, kQuantities> WindowBound::at(double tau) const {
  const double inf = std::numeric_limits<double>::infinity();
  if (!any) return {inf, inf, inf, inf};
  // The decays in double: their rounding (~1e-16 relative) is far below the estimated
  // integration errors that refereeing compares with (run_one). A validated run evaluates
  // at_on on Interval (campaign/validated.cpp).
  return at_on<double>(
      tau, [](double x) { return std::exp(-x); }, [](double x) { return std::max(0.0, x); }, inf);
}

namespace {

// One run of `spec` at the tolerances and step budget of `c`: the tail maxima and window
// ratios (no verdict), and in `claimed` which quantities the window bound claims.
std::optional<RunRecord> simulate_level(const Campaign& c, const RunSpec& spec, long index,
                                        const RunHooks& hooks, const std::atomic<bool>* cancel,
                                        const MakeWindow& window,
                                        std::array<bool, kQuantities>& claimed) {
  sim::Scenario sc = make_scenario(c, spec);
  if (hooks.mutate_control) hooks.mutate_control(sc.control);
  RunRecord r;
  r.index = index;
  r.seed = spec.seed;
  r.kinds = spec.kinds;
  // The tail is checked as the run goes, sample by sample: each needs x̃4, x̃5, z_g and g̃ of
  // step 1 (step1_at gives them bitwise as make_sample would), and the first one also |z_ξ|.
  std::array<double, kQuantities> m{0, 0, 0, 0}, ratio{0, 0, 0, 0};
  const double t_tail = c.t_end - c.tail;
  std::optional<WindowBound> wb;
  double t1 = 0;
  bool finite = true;
  sim::SimOptions o;
  o.max_steps = c.max_steps;
  o.cancel = cancel;
  o.record_from = t_tail;
  o.observe = [&](const sim::Regime& reg, const sim::SimVector& y, double t, int /*side*/) {
    if (t < t_tail) return;
    const ClState<double> s = to_closed_loop(sc, y);
    const Step1Result<double> s1 = step1_at(sc, reg, y, t);
    const std::array<double, kQuantities> v = {std::fabs(s(idx::x4) - s1.tv.x4_star),
                                               std::fabs(s(idx::x5) - s1.v_g(0)), s1.z_g.norm(),
                                               s1.g_tilde.norm()};
    if (!wb) {  // the window starts at its first sample, after the last switch (spec.cpp)
      t1 = t;
      r.z_g_t1 = v[2];
      r.z_xi_t1 = control_at(sc, reg, y, t).s2.z_xi.norm();
      wb = window ? window(r.z_xi_t1, r.z_g_t1) : WindowBound{};
    }
    const std::array<double, kQuantities> b = wb->at(t - t1);
    for (std::size_t q = 0; q < v.size(); ++q) {
      if (!std::isfinite(v[q])) finite = false;
      m[q] = std::max(m[q], v[q]);
      if (std::isfinite(b[q])) ratio[q] = std::max(ratio[q], v[q] / b[q]);
    }
  };
  const sim::SimResult res = simulate(sc, o);
  if (res.stats.stopped && cancel && cancel->load()) return std::nullopt;
  r.steps = res.stats.steps;
  r.t_reached = res.t_final;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  r.observed.fill(nan);
  r.window_ratio.fill(nan);
  r.referee_ratio.fill(nan);
  r.referee_error.fill(nan);
  claimed = wb ? wb->claimed : std::array<bool, kQuantities>{};
  bool final_finite = true;
  for (int i = 0; i < kStateDim; ++i)
    final_finite = final_finite && std::isfinite(res.final_y[std::size_t(i)]);
  if (!final_finite || res.stats.stopped) {
    r.status = final_finite ? RunStatus::kBudget : RunStatus::kNonFinite;
    r.z_g_t1 = r.z_xi_t1 = 0;
    return r;
  }
  if (!finite) {
    r.status = RunStatus::kNonFinite;
    return r;
  }
  r.observed = m;
  if (wb) {
    const std::array<double, kQuantities> b0 = wb->at(0);
    for (std::size_t q = 0; q < kQuantities; ++q)
      if (std::isfinite(b0[q])) r.window_ratio[q] = ratio[q];
  }
  return r;
}

}  // namespace

Verdict referee_step(double ratio, double previous, bool at_floor) {
  if (std::isnan(ratio) || std::isnan(previous)) return Verdict::kUnresolved;
  if (ratio <= 1) return Verdict::kHeld;
  const double e = std::fabs(ratio - previous);
  if (ratio - 1 <= e) return Verdict::kAttained;
  return at_floor || ratio - 1 > kRefereeDecisive * e ? Verdict::kViolated : Verdict::kNone;
}

std::optional<RunRecord> run_one(const Campaign& c, long index, const RunHooks& hooks,
                                 const std::atomic<bool>* cancel, const MakeWindow& window) {
  const RunSpec spec = draw_run(c, index);
  std::array<bool, kQuantities> claimed{};
  std::optional<RunRecord> r0 = simulate_level(c, spec, index, hooks, cancel, window, claimed);
  if (!r0) return r0;
  RunRecord& r = *r0;
  if (r.status != RunStatus::kOk) return r0;  // a non-finite run violates every claimed bound
  // The verdicts at the campaign tolerance; a quantity above its bound is pending (kNone).
  std::array<bool, kQuantities> pending{};
  for (std::size_t q = 0; q < kQuantities; ++q) {
    if (!claimed[q] || std::isnan(r.window_ratio[q])) continue;  // not judged (checked_on)
    if (r.window_ratio[q] <= 1)
      r.verdict[q] = Verdict::kHolds;
    else
      pending[q] = true;
  }
  const auto any_pending = [&] {
    return std::any_of(pending.begin(), pending.end(), [](bool b) { return b; });
  };
  // One referee run of the same draw at the tolerances of `at`, counted in the record.
  const auto referee_run = [&](const Campaign& at) {
    std::array<bool, kQuantities> unused{};
    std::optional<RunRecord> rk = simulate_level(at, spec, index, hooks, cancel, window, unused);
    if (rk) {
      ++r.referee_levels;
      r.referee_steps += rk->steps;
      r.referee_status = rk->status;
    }
    return rk;
  };
  const auto gross = [&](std::size_t q) {
    return pending[q] && r.window_ratio[q] >= 1 + kRefereeGross;
  };
  // A gross excess first: against one looser run, e = |ratio - looser ratio| over-estimates
  // the campaign run's own error; an excess above kRefereeDecisive e is a violation.
  bool any_gross = false;
  for (std::size_t q = 0; q < kQuantities; ++q) any_gross = any_gross || gross(q);
  if (any_gross) {
    Campaign cl = c;
    cl.abs_tol *= kRefereeFactor;
    cl.rel_tol *= kRefereeFactor;
    const std::optional<RunRecord> rl = referee_run(cl);
    if (!rl) return rl;
    for (std::size_t q = 0; q < kQuantities; ++q) {
      if (!gross(q) || rl->status != RunStatus::kOk) continue;
      const double ratio = r.window_ratio[q];
      const double e = std::fabs(rl->window_ratio[q] - ratio);  // NaN: no bound there
      if (ratio - 1 > kRefereeDecisive * e) {
        r.verdict[q] = Verdict::kViolated;
        r.referee_ratio[q] = ratio;
        r.referee_error[q] = e;
        pending[q] = false;
      }
    }
  }
  // A violation decided: the run's other pending quantities are not refereed further.
  if (std::any_of(r.verdict.begin(), r.verdict.end(),
                  [](Verdict v) { return v == Verdict::kViolated; }))
    for (std::size_t q = 0; q < kQuantities; ++q)
      if (pending[q]) pending[q] = false, r.verdict[q] = Verdict::kSkipped;
  // Refereeing: tighter and tighter runs of the same draw until every pending quantity is
  // decided, or the floor is reached.
  Campaign ck = c;
  std::array<double, kQuantities> previous = r.window_ratio;
  while (any_pending() && (ck.abs_tol > kRefereeFloor || ck.rel_tol > kRefereeFloor)) {
    ck.abs_tol = std::max(ck.abs_tol / kRefereeFactor, kRefereeFloor);
    ck.rel_tol = std::max(ck.rel_tol / kRefereeFactor, kRefereeFloor);
    ck.max_steps *= kRefereeBudget;  // 0 (none) stays none
    const bool at_floor = ck.abs_tol <= kRefereeFloor && ck.rel_tol <= kRefereeFloor;
    const std::optional<RunRecord> rk = referee_run(ck);
    if (!rk) return rk;
    for (std::size_t q = 0; q < kQuantities; ++q) {
      if (!pending[q]) continue;
      const double ratio = rk->status == RunStatus::kOk ? rk->window_ratio[q]
                                                        : std::numeric_limits<double>::quiet_NaN();
      r.referee_ratio[q] = ratio;
      r.referee_error[q] = std::fabs(ratio - previous[q]);
      r.verdict[q] = referee_step(ratio, previous[q], at_floor);
      pending[q] = r.verdict[q] == Verdict::kNone;
    }
    previous = rk->window_ratio;
  }
  // Still pending: the campaign's tolerance is at the floor, so no tighter run exists.
  for (std::size_t q = 0; q < kQuantities; ++q)
    if (pending[q]) r.verdict[q] = Verdict::kViolated;
  for (std::size_t q = 0; q < kQuantities; ++q)
    if (r.verdict[q] == Verdict::kViolated) r.window_violations |= 1u << q;
  return r0;
}

}  // namespace skateproof::campaign
