#include "skateproof/sim/closed_loop.hpp"

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <chrono>
#include <cmath>
#include <limits>

namespace skateproof::sim {

Regime regime_between(const Scenario& sc, double t, double t_next, Saturation sat) {
  const double mid = 0.5 * (t + t_next);
  Regime r;
  r.piece = sc.reference.piece_index(mid);
  r.mode = mode_for(sc.control, sc.reference.u_r_piece(r.piece, mid)(0));
  r.sat = sat;
  return r;
}

ClState<double> to_closed_loop(const Scenario& sc, const SimVector& y) {
  ClState<double> s;
  for (int i = 0; i < kStateDim; ++i) s(i) = y[i];
  if (sc.plant == PlantKind::kPhysical) {
    Vec7 p;
    for (int i = 0; i < 7; ++i) p(i) = y[i];
    s.head<7>() = to_model10(sc.control.plant, p);
  }
  return s;
}

SimVector from_closed_loop(const Scenario& sc, const ClState<double>& s) {
  SimVector y;
  for (int i = 0; i < kStateDim; ++i) y[i] = s(i);
  if (sc.plant == PlantKind::kPhysical) {
    const Vec7 p = from_model10(sc.control.plant, s.head<7>());
    for (int i = 0; i < 7; ++i) y[i] = p(i);
  }
  return y;
}

ControlEval control_at(const Scenario& sc, const Regime& r, const SimVector& y, double t) {
  const ClState<double> s = to_closed_loop(sc, y);
  const std::array<Vec3<double>, 2> u = sc.reference.u_r_and_dot_piece(r.piece, t);
  return evaluate_controller(sc.control, r.mode, u[0], u[1], s, r.sat);
}

Step1Result<double> step1_at(const Scenario& sc, const Regime& r, const SimVector& y, double t) {
  return step1(sc.control, r.mode, to_closed_loop(sc, y), sc.reference.u_r_piece(r.piece, t));
}

ClState<double> closed_loop_state_dot(const Scenario& sc, const ControlEval& e,
                                      const ClState<double>& s) {
  ClState<double> d = e.drift;
  const Vec7 x10 = s.head<7>();
  d.head<7>() = model10_rhs(sc.control.plant, sc.friction_k, x10, e.u1, e.u2);
  d(idx::beta) = e.beta_dot;
  return d;
}

void closed_loop_rhs(const Scenario& sc, const Regime& r, const SimVector& y, SimVector& dy,
                     double t, ControlEval* eval) {
  closed_loop_rhs(sc, weight_inverses(sc.control), r, y, dy, t, eval);
}

void closed_loop_rhs(const Scenario& sc, const WeightInverses& w, const Regime& r,
                     const SimVector& y, SimVector& dy, double t, ControlEval* eval) {
  const ClState<double> s = to_closed_loop(sc, y);
  const std::array<Vec3<double>, 2> u = sc.reference.u_r_and_dot_piece(r.piece, t);
  const ControlEval e = evaluate_controller(sc.control, w, r.mode, u[0], u[1], s, r.sat);
  for (int i = 7; i < kStateDim; ++i) dy[i] = e.drift(i);
  dy[idx::beta] = e.beta_dot;
  if (sc.plant == PlantKind::kPhysical) {
    Vec7 p;
    for (int i = 0; i < 7; ++i) p(i) = y[i];
    const Vec7 d = physical_rhs(sc.control.plant, sc.friction_k, p, e.phi_dot, e.tau_psi);
    for (int i = 0; i < 7; ++i) dy[i] = d(i);
  } else {
    const Vec7 d = model10_rhs(sc.control.plant, sc.friction_k, s.head<7>(), e.u1, e.u2);
    for (int i = 0; i < 7; ++i) dy[i] = d(i);
  }
  if (eval) *eval = e;
}

Sample make_sample(const Scenario& sc, const Regime& r, const SimVector& y, double t) {
  const ControlEval e = control_at(sc, r, y, t);
  Sample m;
  m.t = t;
  m.s = to_closed_loop(sc, y);
  const Vec7 p = from_model10(sc.control.plant, m.s.head<7>());
  m.phi = p(pidx::phi);
  m.psi = p(pidx::psi);
  m.psi_dot = p(pidx::psi_dot);
  m.g_tilde = e.s1.g_tilde;
  m.z_g = e.s1.z_g;
  m.z_xi = e.s2.z_xi;
  m.x_star = e.x_star;
  m.alpha_dot1 = e.s1.v_g(1);  // v_g = (x5*, α̇1, α̇2) of (24)/(22)
  m.alpha_dot2 = e.s1.v_g(2);
  m.u1 = e.u1;
  m.u2 = e.u2;
  m.beta_dot = e.beta_dot;
  m.tau_psi = e.tau_psi;
  m.phi_dot = e.phi_dot;
  m.sat_gain = e.sat_gain;
  m.eps1 = e.mode.eps1;
  m.mu = e.mode.mu;
  return m;
}

namespace {

// Saturation event function: |τ_ψ^c| − τ_max, continuous within a segment.
double sat_event(const Scenario& sc, const Regime& r, const SimVector& y, double t) {
  return std::fabs(control_at(sc, r, y, t).tau_c) - sc.control.tau_max;
}

}  // namespace

SimResult simulate(const Scenario& sc, const SimOptions& opt) {
  namespace ode = boost::numeric::odeint;
  const auto clock0 = std::chrono::steady_clock::now();
  SimResult res;
  const double t_end = opt.t_end > 0 ? std::min(opt.t_end, sc.t_end) : sc.t_end;
  const bool saturating = std::isfinite(sc.control.tau_max);

  // Segment ends: chart breakpoints, mode-switching instants, t_end.
  std::vector<double> bounds = sc.reference.breakpoints();
  const auto sw = sc.reference.threshold_crossings(sc.control.threshold);
  bounds.insert(bounds.end(), sw.begin(), sw.end());
  bounds.push_back(t_end);
  std::sort(bounds.begin(), bounds.end());
  bounds.erase(std::remove_if(bounds.begin(), bounds.end(),
                              [&](double b) { return b <= sc.t_start || b > t_end; }),
               bounds.end());
  bounds.erase(std::unique(bounds.begin(), bounds.end()), bounds.end());

  SimVector y = from_closed_loop(sc, sc.initial);
  double t = sc.t_start;
  Saturation sat = Saturation::kOff;
  if (saturating) {
    const Regime r0 = regime_between(sc, t, bounds.front(), Saturation::kOff);
    if (sat_event(sc, r0, y, t) > 0) sat = Saturation::kOn;
  }
  const WeightInverses w_inv = weight_inverses(sc.control);  // the same for the whole run
  auto stepper = ode::make_dense_output(sc.abs_tol * opt.tol_scale, sc.rel_tol * opt.tol_scale,
                                        ode::runge_kutta_dopri5<SimVector>());
  double dt = sc.dt0;
  double next_sample = sc.t_start;
  long n_samples = 0;  // sample instants passed (recorded or before record_from)
  long rhs_evals = 0;
  Regime reg;
  // With breakpoint_rows, grid samples within hold_tol of the breakpoint that ends the
  // segment wait: the two one-sided rows written after the segment replace them.
  double hold = std::numeric_limits<double>::infinity();
  auto emit = [&](const Regime& r, const SimVector& ys, double ts, int side) {
    if (opt.observe) {
      opt.observe(r, ys, ts, side);
      return;
    }
    res.samples.push_back(make_sample(sc, r, ys, ts));
    res.samples.back().side = side;
  };
  auto emit_until = [&](double t_hi, bool inclusive) {
    if (!opt.record) return;
    if (t_hi >= hold) {
      t_hi = hold;
      inclusive = false;
    }
    while (next_sample < t_hi || (inclusive && next_sample <= t_hi)) {
      if (next_sample >= opt.record_from) {
        SimVector ys;
        if (next_sample == stepper.current_time()) {
          ys = stepper.current_state();
        } else {
          stepper.calc_state(next_sample, ys);
        }
        emit(reg, ys, next_sample, 0);
      }
      next_sample = sc.t_start + sc.sample * double(++n_samples);
    }
  };
  if (opt.record) {
    if (!opt.observe) {  // the grid rows (a few more at jumps): no reallocation while recording
      const double from = std::max(sc.t_start, opt.record_from);
      const double rows = (t_end - from) / sc.sample + 2;
      if (rows > 0 && rows < 1e7) res.samples.reserve(std::size_t(rows));
    }
    reg = regime_between(sc, t, bounds.front(), sat);
    if (t >= opt.record_from) emit(reg, y, t, 0);
    next_sample = sc.t_start + sc.sample * double(++n_samples);
  }

  for (std::size_t bi = 0; bi < bounds.size(); ++bi) {
    const double b = bounds[bi];
    const bool jump = opt.breakpoint_rows && bi + 1 < bounds.size();
    const double hold_tol = 1e-9 * std::max(1.0, std::fabs(b));  // far below any sample period
    hold = jump ? b - hold_tol : std::numeric_limits<double>::infinity();
    bool init = true;
    while (t < b) {
      reg = regime_between(sc, t, b, sat);
      auto rhs = [&](const SimVector& yy, SimVector& dd, double tt) {
        ++rhs_evals;
        closed_loop_rhs(sc, w_inv, reg, yy, dd, tt);
      };
      ++res.stats.segments;
      if (init) {
        stepper.initialize(y, t, std::min(dt, b - t));
        init = false;
      }
      bool restart = false;
      while (!restart) {
        const double tc = stepper.current_time();
        if (tc + stepper.current_time_step() > b)
          stepper.initialize(stepper.current_state(), tc, b - tc);
        if ((opt.max_steps > 0 && res.stats.steps >= opt.max_steps) ||
            (opt.cancel && opt.cancel->load(std::memory_order_relaxed))) {
          res.stats.stopped = true;
          break;
        }
        const auto [ta, tb_raw] = stepper.do_step(rhs);
        ++res.stats.steps;
        const bool at_end = b - tb_raw <= 1e-12 * std::max(1.0, std::fabs(b));
        if (saturating) {
          const bool on = sat == Saturation::kOn;
          auto crossed = [&](double e) { return on ? e < 0 : e > 0; };
          const double eb = sat_event(sc, reg, stepper.current_state(), tb_raw);
          if (crossed(eb)) {
            // Locate the event on the dense output by bisection to 1e-13 s.
            double lo = ta, hi = tb_raw;
            SimVector ym;
            while (hi - lo > 1e-13 * std::max(1.0, std::fabs(hi))) {
              const double mid = 0.5 * (lo + hi);
              stepper.calc_state(mid, ym);
              if (crossed(sat_event(sc, reg, ym, mid)))
                hi = mid;
              else
                lo = mid;
            }
            emit_until(hi, true);
            stepper.calc_state(hi, y);
            t = hi;
            sat = on ? Saturation::kOff : Saturation::kOn;
            ++(on ? res.stats.sat_off : res.stats.sat_on);
            dt = stepper.current_time_step();
            init = true;
            restart = true;
            continue;
          }
        }
        emit_until(tb_raw, true);
        y = stepper.current_state();
        t = at_end ? b : tb_raw;
        if (at_end) {
          dt = stepper.current_time_step();
          restart = true;
        }
      }
      if (res.stats.stopped) break;
      if (init && t < b) continue;  // saturation event: new regime, same bound
    }
    if (res.stats.stopped) break;
    t = b;
    if (jump && opt.record) {
      emit_until(b, false);
      while (next_sample <= b + hold_tol)
        next_sample = sc.t_start + sc.sample * double(++n_samples);
      if (b >= opt.record_from) {
        emit(reg, y, b, -1);
        emit(regime_between(sc, b, bounds[bi + 1], sat), y, b, 1);
      }
    }
  }
  res.stats.rhs_evals = rhs_evals;
  res.final_y = y;
  res.final_s = to_closed_loop(sc, y);
  res.t_final = t;
  const auto mode_sw = sc.reference.threshold_crossings(sc.control.threshold);
  res.stats.chart_breaks = static_cast<int>(sc.reference.breakpoints().size());
  res.stats.mode_switches = static_cast<int>(mode_sw.size());
  res.stats.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clock0).count();
  return res;
}

}  // namespace skateproof::sim
