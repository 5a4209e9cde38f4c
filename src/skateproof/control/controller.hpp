#pragma once
/// The controller of Secs. IV–V, written once on the scalar T (double; AD<N, double> for the
/// time derivatives ẋ4*, ẋ5*, ẋ6* of p_ξ (29), which the paper omits as tedious).
///
/// Step 1 (Sec. IV.B): (22) or (24) give v_g = (x5*, α̇) from z_g (15); x4* from (35).
/// x6* from (26). Step 2 (Sec. IV.C): (32) or (33) give v_ξ = (u1, u2, β̇) from z_ξ (30).
/// Sec. V: η̄_r filter, θ̄ filter, (ε1, ε3, μ) switch, saturation, physical inputs φ̇, τ_ψ.
#include <Eigen/Core>
#include <Eigen/LU>

#include "skateproof/control/config.hpp"
#include "skateproof/control/state.hpp"
#include "skateproof/lie/chained.hpp"
#include "skateproof/lie/se2.hpp"
#include "skateproof/scalar/autodiff.hpp"
#include "skateproof/transverse/first_subsystem.hpp"
#include "skateproof/transverse/second_subsystem.hpp"
#include "skateproof/transverse/transverse.hpp"

namespace skateproof {

/// M⁻¹ = adj(M)/det M by cofactors: ring operations only, so no comparison on T (no pivoting)
/// and exact derivatives under autodiff.
template <typename T>
Mat3<T> inverse3(const Mat3<T>& m) {
  Mat3<T> a;
  a(0, 0) = m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1);
  a(0, 1) = m(0, 2) * m(2, 1) - m(0, 1) * m(2, 2);
  a(0, 2) = m(0, 1) * m(1, 2) - m(0, 2) * m(1, 1);
  a(1, 0) = m(1, 2) * m(2, 0) - m(1, 0) * m(2, 2);
  a(1, 1) = m(0, 0) * m(2, 2) - m(0, 2) * m(2, 0);
  a(1, 2) = m(0, 2) * m(1, 0) - m(0, 0) * m(1, 2);
  a(2, 0) = m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0);
  a(2, 1) = m(0, 1) * m(2, 0) - m(0, 0) * m(2, 1);
  a(2, 2) = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
  const T d = transverse::det3(m);
  return a / d;
}

/// The two control laws of Sec. IV, for ż = B v + q and r = K z + q:
/// law (22)/(32): v = −B⁻¹ r;
/// law (24)/(33): v = −(W⁻¹Bᵀ z zᵀ + ε B⁻¹) r / (zᵀ B W⁻¹ Bᵀ z + ε).
/// Both give zᵀ(B v + q) = −zᵀ K z, hence (23)/(34).
template <typename T>
Vec3<T> tf_law(bool weighted, const Mat3<T>& B, const Vec3<T>& z, const Vec3<T>& r,
               const Eigen::Matrix3d& W_inv, double eps) {
  const Vec3<T> binv_r = inverse3(B) * r;
  if (!weighted) return -binv_r;
  const Mat3<T> wi = W_inv.template cast<T>();
  const Vec3<T> bt_z = B.transpose() * z;
  const Vec3<T> a = wi * bt_z;
  const T den = bt_z.dot(a) + T(eps);
  const T z_r = z.dot(r);
  return -(a * z_r + binv_r * T(eps)) / den;
}

template <typename T>
transverse::FcParams<T> fc_params(const ControlConfig& c, const Mode& m) {
  return transverse::FcParams<T>{T(m.eps1), T(c.transverse.eps2), T(m.eps3), T(c.transverse.eps4),
                                 T(m.mu)};
}

/// Everything step 1 and (26) compute from the closed-loop state and u_r.
template <typename T>
struct Step1Result {
  using Scalar = T;
  transverse::TransverseValue<T> tv;  // f_g, x4* and partials at (α, η̄_r)
  Vec3<T> g, g_tilde, z_g, p_g, q_g;
  Mat3<T> B_g;
  Vec3<T> v_g;      // (x5*, α̇)
  T eta_star;       // Sec. V: θ̇_r u_r1/(u_r1² + reg)
  T theta_bar_dot;  // Sec. V: A tanh(B(θ − θ̄))
  T psi;            // ψ from (9)
  T x6_star;        // (26)
  Vec3<T> x_star() const { return Vec3<T>(tv.x4_star, v_g(0), x6_star); }
};

/// Sec. V: η* = θ̇_r u_r1/(u_r1² + reg), the input of the η̄_r filter.
template <typename T>
T eta_star(const ControlConfig& c, const Vec3<T>& u_r) {
  return u_r(2) * u_r(0) / (u_r(0) * u_r(0) + T(c.eta_reg));
}

/// Sec. V: θ̄̇ = A tanh(B(θ − θ̄)), the filtered θ used in (26).
template <typename T>
T theta_bar_dot(const ControlConfig& c, const ClState<T>& s) {
  using std::tanh;
  return T(c.theta_A) * tanh(T(c.theta_B) * (s(idx::x3) - s(idx::theta_bar)));
}

/// W_g⁻¹ and W_ξ⁻¹ of (24) and (33), formed once by a caller that evaluates the controller
/// many times (a simulation: three times per right-hand side otherwise).
struct WeightInverses {
  Eigen::Matrix3d W_g_inv, W_xi_inv;
};
inline WeightInverses weight_inverses(const ControlConfig& c) {
  return WeightInverses{c.W_g.inverse(), c.W_xi.inverse()};
}

/// Step 1 with W_g⁻¹ = W_g_inv and the trigonometric values of α (alpha_trig(α1, α2), or for
/// autodiff over double the same values with the chain rule, as evaluate_controller forms
/// them from its double pass): bitwise the same as the overload below.
template <typename T>
Step1Result<T> step1(const ControlConfig& c, const Mode& mode, const ClState<T>& s,
                     const Vec3<T>& u_r, const Eigen::Matrix3d& W_g_inv,
                     const transverse::AlphaTrig<T>& at) {
  Step1Result<T> r;
  r.tv = transverse_value(fc_params<T>(c, mode), at, s(idx::eta));
  r.g = Vec3<T>(s(idx::x1), s(idx::x2), s(idx::x3));
  const Vec3<T> g_r(s(idx::xr), s(idx::yr), s(idx::thr));
  r.g_tilde = transverse::pose_error(g_r, r.g);
  r.z_g = transverse::z_g(r.g_tilde, r.tv.f_g);
  r.p_g = transverse::p_g(r.g_tilde, u_r);
  const Mat3<T> ra = transverse::RA_g(r.z_g, r.tv.f_g);  // shared by (21)'s B_g and q_g
  r.q_g = q_g(ra, r.z_g, r.tv, s(idx::eta_dot), r.p_g);
  r.B_g = B_g(ra, r.tv);
  const Vec3<T> rhs = c.K_g.template cast<T>() * r.z_g + r.q_g;
  r.v_g = tf_law<T>(c.step1 == 24, r.B_g, r.z_g, rhs, W_g_inv, c.eps_g);
  r.eta_star = eta_star(c, u_r);
  r.theta_bar_dot = theta_bar_dot(c, s);
  const double m = c.plant.m, J = c.plant.J, Jb = c.plant.Jb;
  // (9): x7 = −(Jb/m)((1 + J/Jb) θ + ψ).
  r.psi = -(m / Jb) * s(idx::x7) - (1 + J / Jb) * s(idx::x3);
  // (26), with θ̇ read as the derivative of the filtered θ̄ (Sec. V; the OCR drops the bar).
  r.x6_star = -(Jb / m) * (1 + J / Jb) * r.theta_bar_dot + c.k7 * (Jb / m) * r.psi;
  return r;
}

template <typename T>
Step1Result<T> step1(const ControlConfig& c, const Mode& mode, const ClState<T>& s,
                     const Vec3<T>& u_r) {
  return step1(c, mode, s, u_r, c.W_g.inverse(), transverse::alpha_trig(s(idx::a1), s(idx::a2)));
}

/// The part of the closed-loop derivative that does not involve (u1, u2, β̇): components x4,
/// x5, x6 and β are zero (they are the u-driven ones). x* depends on none of x4, x5, x6, β
/// (tests/control: "x* does not depend on the u-driven states"), so ẋ* = ∇x*·drift + ∂x*/∂t.
/// With η* and θ̄̇ given (step 1 has them: the Step1Result overload saves their tanh).
template <typename T>
ClState<T> drift(const ControlConfig& c, const ClState<T>& s, const Vec3<T>& u_r,
                 const T& alpha1_dot, const T& alpha2_dot, const T& eta_star_u,
                 const T& theta_bar_dot_s) {
  using std::cos;
  using std::sin;
  ClState<T> d = ClState<T>::Constant(T(0));
  d(idx::x1) = cos(s(idx::x3)) * s(idx::x5);  // (10)
  d(idx::x2) = sin(s(idx::x3)) * s(idx::x5);
  d(idx::x3) = s(idx::x4) * s(idx::x5);
  d(idx::x7) = s(idx::x6);
  const Vec3<T> gr_dot = lie::rot_bar(s(idx::thr)) * u_r;  // (12)
  d(idx::xr) = gr_dot(0);
  d(idx::yr) = gr_dot(1);
  d(idx::thr) = gr_dot(2);
  d(idx::a1) = alpha1_dot;
  d(idx::a2) = alpha2_dot;
  d(idx::eta) = s(idx::eta_dot);
  d(idx::eta_dot) = -T(c.eta_a) * s(idx::eta_dot) - T(c.eta_b) * (s(idx::eta) - eta_star_u);
  d(idx::theta_bar) = theta_bar_dot_s;
  return d;
}

template <typename T>
ClState<T> drift(const ControlConfig& c, const ClState<T>& s, const Vec3<T>& u_r,
                 const T& alpha1_dot, const T& alpha2_dot) {
  return drift(c, s, u_r, alpha1_dot, alpha2_dot, eta_star(c, u_r), theta_bar_dot(c, s));
}

template <typename T>
ClState<T> drift(const ControlConfig& c, const ClState<T>& s, const Vec3<T>& u_r,
                 const Step1Result<T>& r) {
  return drift(c, s, u_r, r.v_g(1), r.v_g(2), r.eta_star, r.theta_bar_dot);
}

/// Step 2 (Sec. IV.C) from x = (x4, x5, x6), x* and ẋ*, β.
template <typename T>
struct Step2Result {
  using Scalar = T;
  Vec3<T> xi, p_xi, h, dh, z_xi, q_xi;
  Mat3<T> B_xi;
  Vec3<T> v_xi;  // (u1, u2, β̇) before saturation
};

/// Step 2 with W_ξ⁻¹ = W_xi_inv.
template <typename T>
Step2Result<T> step2(const ControlConfig& c, const Vec3<T>& x456, const Vec3<T>& x_star,
                     const Vec3<T>& x_star_dot, const T& beta, const Eigen::Matrix3d& W_xi_inv) {
  Step2Result<T> r;
  const transverse::HParams<T> hp{T(c.transverse.eps5), T(c.transverse.eps6)};
  r.xi = transverse::xi(x456, x_star);                     // (27)
  r.p_xi = transverse::p_xi(r.xi, x_star(0), x_star_dot);  // (29)
  r.h = h_fn(hp, beta);                                    // (39)
  r.dh = dh_dbeta(hp, beta);
  r.z_xi = transverse::z_xi(r.xi, r.h);    // (30)
  r.q_xi = transverse::q_xi(r.p_xi, r.h);  // (31)
  r.B_xi = transverse::B_xi(r.z_xi, r.h, r.dh);
  const Vec3<T> rhs = c.K_xi.template cast<T>() * r.z_xi + r.q_xi;
  r.v_xi = tf_law<T>(c.step2 == 33, r.B_xi, r.z_xi, rhs, W_xi_inv, c.eps_xi);
  return r;
}

template <typename T>
Step2Result<T> step2(const ControlConfig& c, const Vec3<T>& x456, const Vec3<T>& x_star,
                     const Vec3<T>& x_star_dot, const T& beta) {
  return step2(c, x456, x_star, x_star_dot, beta, c.W_xi.inverse());
}

/// z_ξ as a function of the closed-loop state and u_r (for the (34) tests).
template <typename T>
Vec3<T> z_xi_of_state(const ControlConfig& c, const Mode& mode, const ClState<T>& s,
                      const Vec3<T>& u_r) {
  const Step1Result<T> r = step1(c, mode, s, u_r);
  const Vec3<T> x456(s(idx::x4), s(idx::x5), s(idx::x6));
  return transverse::z_xi(
      transverse::xi(x456, r.x_star()),
      h_fn(transverse::HParams<T>{T(c.transverse.eps5), T(c.transverse.eps6)}, s(idx::beta)));
}

/// Saturation policy: kAuto applies the gain min(1, τ_max/|τ_ψ^c|); kOff and kOn fix the
/// regime (the integrator holds one regime per segment, switching at located events).
enum class Saturation { kAuto, kOff, kOn };

/// One full evaluation of the controller (double), with every intermediate quantity.
struct ControlEval {
  Mode mode;
  Vec3<double> u_r, u_r_dot;
  Step1Result<double> s1;
  Vec3<double> x_star, x_star_dot;
  Step2Result<double> s2;
  double tau_c = 0;                     // τ_ψ^c from the unsaturated (u1, u2) (Sec. V)
  double sat_gain = 1;                  // min(1, τ_max/|τ_ψ^c|) or as fixed by the regime
  double u1 = 0, u2 = 0, beta_dot = 0;  // after saturation
  double tau_psi = 0, phi_dot = 0;      // physical inputs, (7)–(8)
  ClState<double> drift;                // u-free part of the closed-loop derivative
};

/// Evaluates the controller at closed-loop state s with reference velocity u_r and its time
/// derivative u_r_dot (of the chart piece in force).
ControlEval evaluate_controller(const ControlConfig& c, const Mode& mode, const Vec3<double>& u_r,
                                const Vec3<double>& u_r_dot, const ClState<double>& s,
                                Saturation sat = Saturation::kAuto);
/// The same with W⁻¹ given (w = weight_inverses(c)): bitwise the same result.
ControlEval evaluate_controller(const ControlConfig& c, const WeightInverses& w, const Mode& mode,
                                const Vec3<double>& u_r, const Vec3<double>& u_r_dot,
                                const ClState<double>& s, Saturation sat = Saturation::kAuto);

/// τ_ψ = −m(1 + (J/m)η²) u2 − J u1 v_x (from (7)–(8)).
inline double tau_from_u(const model::PlantParams& p, double eta, double v_x, double u1,
                         double u2) {
  return -p.m * (1 + (p.J / p.m) * eta * eta) * u2 - p.J * u1 * v_x;
}

}  // namespace skateproof
