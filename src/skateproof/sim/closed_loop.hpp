#pragma once
/// The closed loop of Sec. V on Boost.Odeint: dense-output Dormand–Prince (runge_kutta_dopri5),
/// one regime (chart piece, (ε1, ε3, μ) mode, saturation on/off) per integration segment.
/// Segments end at the chart's breakpoints and at the mode-switching instants (known from the
/// chart) and where saturation turns on or off (events located on the dense output), so no
/// step straddles a discontinuity or a kink.
#include <array>
#include <atomic>
#include <functional>
#include <vector>

#include "skateproof/control/controller.hpp"
#include "skateproof/sim/scenario.hpp"

namespace skateproof::sim {

/// The integrated vector: for the physical plant the first 7 entries are
/// (x, y, θ, φ, v_x, ψ, ψ̇); for the nominal plant they are x1..x7 of (10). The remaining 9 are
/// the controller's (x_r, y_r, θ_r, α1, α2, β, η̄, η̄̇, θ̄), as in ClState.
using SimVector = std::array<double, kStateDim>;

struct Regime {
  int piece = 0;
  Mode mode;
  Saturation sat = Saturation::kOff;
};

/// The regime in force on (t, t_next): piece and mode evaluated at the midpoint.
Regime regime_between(const Scenario& sc, double t, double t_next, Saturation sat);

/// Closed-loop state in model-(10) coordinates from the integrated vector.
ClState<double> to_closed_loop(const Scenario& sc, const SimVector& y);
SimVector from_closed_loop(const Scenario& sc, const ClState<double>& s);

/// Controller at (y, t) in regime r.
ControlEval control_at(const Scenario& sc, const Regime& r, const SimVector& y, double t);
/// Step 1 alone at (y, t) in regime r: control_at(...).s1, bitwise, at a quarter of the cost
/// (no ẋ* by autodiff, no step 2).
Step1Result<double> step1_at(const Scenario& sc, const Regime& r, const SimVector& y, double t);

/// dy/dt of the closed loop in regime r; `eval` (if non-null) receives the controller output.
void closed_loop_rhs(const Scenario& sc, const Regime& r, const SimVector& y, SimVector& dy,
                     double t, ControlEval* eval = nullptr);
/// The same with W⁻¹ given (w = weight_inverses(sc.control), formed once per run): bitwise.
void closed_loop_rhs(const Scenario& sc, const WeightInverses& w, const Regime& r,
                     const SimVector& y, SimVector& dy, double t, ControlEval* eval = nullptr);

/// Closed-loop derivative in model-(10) coordinates (DESIGN.md state_dot order), with the
/// scenario's friction mapped by proofs/friction.md.
ClState<double> closed_loop_state_dot(const Scenario& sc, const ControlEval& e,
                                      const ClState<double>& s);

/// One reference term (reference.hpp) at t on any scalar: coef (t − shift)^power
/// trig(freq (t − shift) + phase), the power by repeated products. For double it equals
/// RefTerm::value up to std::pow's rounding (tests/sim: "the templated closed loop").
template <typename T>
T ref_term_at(const RefTerm& r, const T& t) {
  using std::cos;
  using std::sin;
  const T s = t - T(r.shift);
  T p = T(r.coef);
  for (int k = 0; k < r.power; ++k) p = p * s;
  if (r.trig == RefTerm::Trig::kCos) p = p * cos(T(r.freq) * s + T(r.phase));
  if (r.trig == RefTerm::Trig::kSin) p = p * sin(T(r.freq) * s + T(r.phase));
  return p;
}
/// u_r of piece i at t on any scalar (the piece's smooth extension, as u_r_piece).
template <typename T>
Vec3<T> u_r_piece_at(const Reference& ref, int i, const T& t) {
  Vec3<T> u(T(0.0), T(0.0), T(0.0));
  for (int c = 0; c < 3; ++c)
    for (const RefTerm& term : ref.pieces[std::size_t(i)].u[std::size_t(c)])
      u(c) = u(c) + ref_term_at(term, t);
  return u;
}

/// The closed loop on model (10) without friction or saturation (the loop of the Appendix),
/// written once on the scalar T: double (checked against closed_loop_rhs), Series<Interval>
/// and Series<AD<N, Interval>> for the validated integrator (validated/closed_loop.hpp). The
/// controller is evaluate_controller's: step 1, the u-free drift, ẋ* as the directional
/// derivative along (drift, u̇_r) by AD<1, T>, u̇_r as the derivative of u_r in t, step 2; then
/// (10) is the drift plus (u1, x4 u2, u2) in (x4, x5, x6) and β̇.
template <typename T>
ClState<T> nominal_closed_loop(const Scenario& sc, const Regime& r, const ClState<T>& s,
                               const T& t) {
  using A1 = Eigen::AutoDiffScalar<Eigen::Matrix<T, 1, 1>>;
  const ControlConfig& c = sc.control;
  const Vec3<A1> ua =
      u_r_piece_at<A1>(sc.reference, r.piece, A1(t, Eigen::Matrix<T, 1, 1>(T(1.0))));
  const Vec3<T> u_r(ua(0).value(), ua(1).value(), ua(2).value());
  const Step1Result<T> s1 = step1(c, r.mode, s, u_r);
  ClState<T> d = drift(c, s, u_r, s1);
  ClState<A1> sa;
  for (int i = 0; i < kStateDim; ++i) sa(i) = A1(s(i), Eigen::Matrix<T, 1, 1>(d(i)));
  const Step1Result<A1> ra = step1(c, r.mode, sa, ua);
  const Vec3<T> x_star_dot(ra.tv.x4_star.derivatives()(0), ra.v_g(0).derivatives()(0),
                           ra.x6_star.derivatives()(0));
  const Vec3<T> x456(s(idx::x4), s(idx::x5), s(idx::x6));
  const Step2Result<T> s2 = step2(c, x456, s1.x_star(), x_star_dot, s(idx::beta));
  d(idx::x4) = s2.v_xi(0);
  d(idx::x5) = s(idx::x4) * s2.v_xi(1);
  d(idx::x6) = s2.v_xi(1);
  d(idx::beta) = s2.v_xi(2);
  return d;
}

struct Sample {
  double t = 0;
  /// At a breakpoint of the chart or a mode switch (the controls jump there) a run has two
  /// rows: −1 the left limit (the regime that ends), +1 the right limit (the one that starts,
  /// as `skateproof control` reports). 0: an ordinary sample.
  int side = 0;
  ClState<double> s;                     // model-(10) coordinates + controller states
  double phi = 0, psi = 0, psi_dot = 0;  // physical angles (8)-(9), ψ̇ in rad/s
  Vec3<double> g_tilde, z_g, z_xi;
  Vec3<double> x_star;                    // (x4*, x5*, x6*): x̃ = (x4, x5, x6) − x* (27)
  double alpha_dot1 = 0, alpha_dot2 = 0;  // α̇ of (24) or (22)
  double u1 = 0, u2 = 0, beta_dot = 0, tau_psi = 0, phi_dot = 0, sat_gain = 1;
  double eps1 = 0, mu = 0;
};

struct SimStats {
  long steps = 0, rhs_evals = 0;
  int segments = 0, chart_breaks = 0, mode_switches = 0, sat_on = 0, sat_off = 0;
  double seconds = 0;
  bool stopped = false;  // max_steps reached or cancelled before t_end
};

/// A sample instant handed to SimOptions::observe: the regime in force, the integrated vector
/// (on the dense output) and t; side as in Sample.
using SampleObserver = std::function<void(const Regime& r, const SimVector& y, double t, int side)>;

struct SimOptions {
  double tol_scale = 1.0;                     // multiplies abs_tol and rel_tol
  bool record = true;                         // keep samples every sc.sample seconds
  double record_from = -1e300;                // keep only the samples at t >= record_from
  double t_end = -1;                          // < 0: the scenario's t_end
  bool breakpoint_rows = false;               // both one-sided samples at each jump (Sample)
  long max_steps = 0;                         // > 0: stop (stats.stopped) after this many steps
  const std::atomic<bool>* cancel = nullptr;  // checked every step; set: stop (stats.stopped)
  /// If set (with record), called at every sample instant instead of storing a Sample: for a
  /// caller that needs only part of one (a Monte-Carlo run reads 5 of its fields at 10^4
  /// instants; make_sample evaluates the whole controller and a Sample is ~100 doubles).
  SampleObserver observe;
};

struct SimResult {
  std::vector<Sample> samples;
  SimVector final_y{};
  ClState<double> final_s;
  double t_final = 0;
  SimStats stats;
};

SimResult simulate(const Scenario& sc, const SimOptions& opt = {});

/// The sample of (y, t) in regime r.
Sample make_sample(const Scenario& sc, const Regime& r, const SimVector& y, double t);

}  // namespace skateproof::sim
