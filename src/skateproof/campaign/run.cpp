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
  return index == o.index && seed == o.seed && status == o.status && steps == o.steps &&
         t_reached == o.t_reached && kinds == o.kinds && window_violations == o.window_violations &&
         z_g_t1 == o.z_g_t1 && z_xi_t1 == o.z_xi_t1;
}

std::array<double, kQuantities> WindowBound::at(double tau) const {
  std::array<double, kQuantities> b;
  b.fill(std::numeric_limits<double>::infinity());
  if (!any) return b;
  // The decays in double: their rounding is far below the slack of exceeds().
  const double dx = delta * std::exp(-lambda_xi * tau);
  b[0] = x4 + dx;
  b[1] = x5 + c5 * dx;
  if (z_claim) {
    b[2] = B + std::max(0.0, z_g_t1 - B) * std::exp(-a * tau);
    b[3] = b[2] + f_g;
  }
  return b;
}

std::optional<RunRecord> run_one(const Campaign& c, long index, const RunHooks& hooks,
                                 const std::atomic<bool>* cancel, const MakeWindow& window) {
  const RunSpec spec = draw_run(c, index);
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
      if (std::isfinite(b[q])) {
        ratio[q] = std::max(ratio[q], v[q] / b[q]);
        if (exceeds(v[q], b[q])) r.window_violations |= 1u << q;
      }
    }
  };
  const sim::SimResult res = simulate(sc, o);
  if (res.stats.stopped && cancel && cancel->load()) return std::nullopt;
  r.steps = res.stats.steps;
  r.t_reached = res.t_final;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  r.observed.fill(nan);
  r.window_ratio.fill(nan);
  bool final_finite = true;
  for (int i = 0; i < kStateDim; ++i)
    final_finite = final_finite && std::isfinite(res.final_y[std::size_t(i)]);
  if (!final_finite) {
    r.status = RunStatus::kNonFinite;
    r.window_violations = 0;
    r.z_g_t1 = r.z_xi_t1 = 0;
    return r;
  }
  if (res.stats.stopped) {
    r.status = RunStatus::kBudget;
    r.window_violations = 0;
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

}  // namespace skateproof::campaign
