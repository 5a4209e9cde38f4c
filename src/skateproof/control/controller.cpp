#include "skateproof/control/controller.hpp"

#include <cmath>

namespace skateproof {

namespace {

/// sin and cos of an autodiff angle from their values sc at x.value() (computed by the double
/// pass): sin_cos(x)'s rule, (sin v, v' cos v) and (cos v, v' (−sin v)), so bitwise sin_cos(x).
AD<1, double> ad_sin(const AD<1, double>& x, const SinCos<double>& sc) {
  return AD<1, double>(sc.s, x.derivatives() * sc.c);
}
AD<1, double> ad_cos(const AD<1, double>& x, const SinCos<double>& sc) {
  return AD<1, double>(sc.c, x.derivatives() * (-sc.s));
}

/// alpha_trig(a1, a2) on autodiff from the double pass's values v at (a1, a2).value(): the
/// angles 2α_i formed as alpha_trig forms them, their sin and cos not recomputed.
transverse::AlphaTrig<AD<1, double>> alpha_trig_from(const transverse::AlphaTrig<double>& v,
                                                     const AD<1, double>& a1,
                                                     const AD<1, double>& a2) {
  using A1 = AD<1, double>;
  const A1 d1 = lit<A1>(2) * a1, d2 = lit<A1>(2) * a2;
  const SinCos<double> t1{v.t.s1, v.t.c1}, t2{v.t.s2, v.t.c2}, u1{v.t.s2a1, v.c2a1},
      u2{v.t.s2a2, v.c2a2};
  return transverse::AlphaTrig<A1>{
      transverse::FcTrig<A1>{ad_sin(a1, t1), ad_cos(a1, t1), ad_sin(a2, t2), ad_cos(a2, t2),
                             ad_sin(d1, u1), ad_sin(d2, u2)},
      ad_cos(d1, u1), ad_cos(d2, u2)};
}

}  // namespace

ControlEval evaluate_controller(const ControlConfig& c, const Mode& mode, const Vec3<double>& u_r,
                                const Vec3<double>& u_r_dot, const ClState<double>& s,
                                Saturation sat) {
  return evaluate_controller(c, weight_inverses(c), mode, u_r, u_r_dot, s, sat);
}

ControlEval evaluate_controller(const ControlConfig& c, const WeightInverses& w, const Mode& mode,
                                const Vec3<double>& u_r, const Vec3<double>& u_r_dot,
                                const ClState<double>& s, Saturation sat) {
  ControlEval e;
  e.mode = mode;
  e.u_r = u_r;
  e.u_r_dot = u_r_dot;
  const transverse::AlphaTrig<double> at = transverse::alpha_trig(s(idx::a1), s(idx::a2));
  e.s1 = step1(c, mode, s, u_r, w.W_g_inv, at);
  e.drift = drift(c, s, u_r, e.s1);
  e.x_star = e.s1.x_star();

  // ẋ* by forward-mode autodiff along the closed-loop flow: one directional derivative with
  // the state seeded by its u-free derivative and u_r by u̇_r (∂x*/∂t enters only through u_r).
  using A1 = AD<1, double>;
  ClState<A1> sa;
  for (int i = 0; i < kStateDim; ++i) sa(i) = A1(s(i), Eigen::Matrix<double, 1, 1>(e.drift(i)));
  Vec3<A1> ua;
  for (int i = 0; i < 3; ++i) ua(i) = A1(u_r(i), Eigen::Matrix<double, 1, 1>(u_r_dot(i)));
  const Step1Result<A1> ra =
      step1(c, mode, sa, ua, w.W_g_inv, alpha_trig_from(at, sa(idx::a1), sa(idx::a2)));
  e.x_star_dot = Vec3<double>(ra.tv.x4_star.derivatives()(0), ra.v_g(0).derivatives()(0),
                              ra.x6_star.derivatives()(0));

  const Vec3<double> x456(s(idx::x4), s(idx::x5), s(idx::x6));
  e.s2 = step2(c, x456, e.x_star, e.x_star_dot, s(idx::beta), w.W_xi_inv);

  const double eta = s(idx::x4), vx = s(idx::x5);
  e.tau_c = tau_from_u(c.plant, eta, vx, e.s2.v_xi(0), e.s2.v_xi(1));
  const double ratio = c.tau_max / std::fabs(e.tau_c);  // +∞ when τ_max = ∞ or τ_c = 0
  switch (sat) {
    case Saturation::kAuto:
      e.sat_gain = ratio < 1 ? ratio : 1.0;
      break;
    case Saturation::kOff:
      e.sat_gain = 1.0;
      break;
    case Saturation::kOn:
      e.sat_gain = ratio;
      break;
  }
  e.u1 = e.sat_gain * e.s2.v_xi(0);
  e.u2 = e.sat_gain * e.s2.v_xi(1);
  e.beta_dot = e.sat_gain * e.s2.v_xi(2);
  e.tau_psi = tau_from_u(c.plant, eta, vx, e.u1, e.u2);
  // (8): u1 = φ̇/(l cos²φ), cos²φ = 1/(1 + (l η)²) since η = tan φ / l.
  const double l = c.plant.l;
  e.phi_dot = e.u1 * l / (1 + l * l * eta * eta);
  return e;
}

}  // namespace skateproof
