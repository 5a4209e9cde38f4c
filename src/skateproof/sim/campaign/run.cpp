#include "skateproof/sim/campaign/run.hpp"

#include <cmath>
#include <limits>

#include "skateproof/sim/closed_loop.hpp"
#include "skateproof/sim/campaign/draw.hpp"

namespace skateproof::campaign {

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

}  // namespace skateproof::campaign
