// Properties of the controller of Secs. IV–V along the flows they are stated for.
#include <catch2/catch.hpp>
#include <cmath>
#include <boost/numeric/odeint.hpp>
#include <random>

#include "skateproof/control/controller.hpp"
#include "skateproof/sim/closed_loop.hpp"
#include "skateproof/sim/scenario.hpp"

namespace {

using namespace skateproof;
using A1 = AD<1, double>;

// (23) and (34) are algebraic identities once ẋ* is exact: a directional derivative by
// autodiff reproduces them to rounding. |z|² terms are O(1)–O(10²) and the expressions
// involve B⁻¹ with det H̄_g ≥ 0.003 (μ = 1), so rounding is amplified by ≲ 10³–10⁴:
// 1e-9 relative (with an absolute floor of 1e-9) leaves a wide margin and still catches any
// missing term (a wrong sign or dropped ẋ* term gives O(1) relative errors).
constexpr double kIdentityRel = 1e-9;
constexpr double kIdentityAbs = 1e-9;

sim::Scenario section5() {
  return sim::load_scenario(SKATEPROOF_SOURCE_DIR "/data/scenarios/paper-section5-nominal.toml");
}

ClState<double> random_state(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ClState<double> s;
  for (int i = 0; i < kStateDim; ++i) s(i) = u(rng);
  s(idx::x3) *= 3;
  s(idx::thr) *= 3;
  s(idx::a1) *= 3.14;
  s(idx::a2) *= 3.14;
  s(idx::beta) *= 3.14;
  s(idx::x5) *= 2;
  return s;
}

ClState<A1> seeded(const ClState<double>& s, const ClState<double>& ds) {
  ClState<A1> a;
  for (int i = 0; i < kStateDim; ++i) a(i) = A1(s(i), Eigen::Matrix<double, 1, 1>(ds(i)));
  return a;
}

Vec3<A1> seeded(const Vec3<double>& v, const Vec3<double>& dv) {
  Vec3<A1> a;
  for (int i = 0; i < 3; ++i) a(i) = A1(v(i), Eigen::Matrix<double, 1, 1>(dv(i)));
  return a;
}

// The flow of (11) (x4 = x4*, x5 = x5*), with the reference (12) and the filters.
ClState<double> flow_11(const ControlConfig& c, const Mode& m, const ClState<double>& s,
                        const Vec3<double>& ur) {
  const Step1Result<double> r = step1(c, m, s, ur);
  ClState<double> d = drift(c, s, ur, r);
  const double x5s = r.v_g(0);
  d(idx::x1) = std::cos(s(idx::x3)) * x5s;
  d(idx::x2) = std::sin(s(idx::x3)) * x5s;
  d(idx::x3) = r.tv.x4_star * x5s;
  return d;
}

// A closed-loop point at time t: reference, mode, controller and the full derivative along
// (10) without friction or saturation.
struct LoopPoint {
  Vec3<double> ur, urd;
  Mode m;
  ControlEval e;
  ClState<double> ds;
};

LoopPoint loop_point(const sim::Scenario& sc, const ControlConfig& c, const ClState<double>& s,
                     double t) {
  LoopPoint p;
  const int piece = sc.reference.piece_index(t);
  p.ur = sc.reference.u_r_piece(piece, t);
  p.urd = sc.reference.u_r_dot_piece(piece, t);
  p.m = mode_for(c, p.ur(0));
  p.e = evaluate_controller(c, p.m, p.ur, p.urd, s, Saturation::kOff);
  sim::Scenario s2 = sc;
  s2.control = c;
  s2.friction_k = 0;
  p.ds = sim::closed_loop_state_dot(s2, p.e, s);
  return p;
}

}  // namespace

TEST_CASE("(23): d/dt|z_g|^2 = -2 z_g' K_g z_g along (11), for (22) and (24)", "[control]") {
  const sim::Scenario sc = section5();
  std::mt19937 rng(23);
  for (int law : {22, 24}) {
    ControlConfig c = sc.control;
    c.step1 = law;
    c.K_g << 1.0, 0.2, 0.0, 0.2, 2.0, 0.1, 0.0, 0.1, 0.5;  // a non-diagonal positive definite gain
    for (int k = 0; k < 200; ++k) {
      const ClState<double> s = random_state(rng);
      const double t = 40.0 * k / 200.0 + 0.013;
      const int piece = sc.reference.piece_index(t);
      const Vec3<double> ur = sc.reference.u_r_piece(piece, t);
      const Vec3<double> urd = sc.reference.u_r_dot_piece(piece, t);
      const Mode m = mode_for(c, ur(0));
      const ClState<double> ds = flow_11(c, m, s, ur);
      const Step1Result<A1> ra = step1(c, m, seeded(s, ds), seeded(ur, urd));
      const A1 n2 = ra.z_g.squaredNorm();
      Vec3<double> z;
      for (int i = 0; i < 3; ++i) z(i) = ra.z_g(i).value();
      const double expected = -2.0 * z.dot(c.K_g * z);
      const double got = n2.derivatives()(0);
      INFO("law " << law << " t " << t);
      REQUIRE(std::fabs(got - expected) <= kIdentityAbs + kIdentityRel * std::fabs(expected));
      if (law == 22) {
        // (22) gives ż_g = −K_g z_g componentwise.
        Vec3<double> zd;
        for (int i = 0; i < 3; ++i) zd(i) = ra.z_g(i).derivatives()(0);
        REQUIRE((zd + c.K_g * z).norm() <= kIdentityAbs + kIdentityRel * (c.K_g * z).norm());
      }
    }
  }
}

TEST_CASE("(34): d/dt|z_xi|^2 = -2 z_xi' K_xi z_xi along (10), for (32) and (33)", "[control]") {
  const sim::Scenario sc = section5();
  std::mt19937 rng(34);
  for (int law : {32, 33}) {
    for (int law1 : {22, 24}) {
      ControlConfig c = sc.control;
      c.step2 = law;
      c.step1 = law1;
      for (int k = 0; k < 200; ++k) {
        const ClState<double> s = random_state(rng);
        const double t = 70.0 * k / 200.0 + 0.011;
        const LoopPoint p = loop_point(sc, c, s, t);
        const Vec3<A1> z = z_xi_of_state(c, p.m, seeded(s, p.ds), seeded(p.ur, p.urd));
        const A1 n2 = z.squaredNorm();
        Vec3<double> zv;
        for (int i = 0; i < 3; ++i) zv(i) = z(i).value();
        const double expected = -2.0 * zv.dot(c.K_xi * zv);
        INFO("laws " << law1 << "/" << law << " t " << t);
        REQUIRE(std::fabs(n2.derivatives()(0) - expected) <=
                kIdentityAbs + kIdentityRel * std::fabs(expected));
      }
    }
  }
}

TEST_CASE("x* does not depend on the u-driven states x4, x5, x6, beta", "[control]") {
  // The paper: ẋ5* "does not involve the control inputs u1 and u2". Full gradient by AD<16>.
  const sim::Scenario sc = section5();
  std::mt19937 rng(5);
  using A16 = AD<kStateDim, double>;
  for (int k = 0; k < 50; ++k) {
    const ClState<double> s = random_state(rng);
    ClState<A16> a;
    for (int i = 0; i < kStateDim; ++i) a(i) = ad_variable<kStateDim, double>(s(i), i);
    const Vec3<double> ur = sc.reference.u_r(7.5);
    Vec3<A16> ua;
    for (int i = 0; i < 3; ++i) ua(i) = ad_constant<kStateDim, double>(ur(i));
    const Step1Result<A16> r = step1(sc.control, mode_for(sc.control, ur(0)), a, ua);
    const Vec3<A16> xs = r.x_star();
    for (int j = 0; j < 3; ++j)
      for (int i : {idx::x4, idx::x5, idx::x6, idx::beta}) REQUIRE(xs(j).derivatives()(i) == 0.0);
    // And it does depend on the others (the seeds reach it).
    REQUIRE(xs(1).derivatives()(idx::x1) != 0.0);
  }
}

TEST_CASE("inverse3 and the weighted laws (24)/(33) solve z'(Bv + q) = -z'Kz", "[control]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 100; ++k) {
    Mat3<double> B = Mat3<double>::Identity() * 2;
    for (int i = 0; i < 9; ++i) B(i) += u(rng);
    const Vec3<double> z(u(rng), u(rng), u(rng)), q(u(rng), u(rng), u(rng));
    REQUIRE((inverse3(B) * B - Mat3<double>::Identity()).norm() <
            1e-12 * B.norm() * inverse3(B).norm());
    const Eigen::Matrix3d W = Eigen::Vector3d(1, 0.01, 0.01).asDiagonal();
    const Vec3<double> r = z + q;  // K = I
    const Vec3<double> v = tf_law<double>(true, B, z, r, W.inverse(), 0.01);
    REQUIRE(std::fabs(z.dot(B * v + q) + z.dot(z)) <
            1e-12 * (1 + z.squaredNorm() + std::fabs(z.dot(q))) * 1e3);
  }
}

TEST_CASE("(42) along the full closed loop (10): the printed factor 1 must be 2", "[control]") {
  // Derivation: ż_g = B_g v_g + q_g + R̄(z_g3) A_g Δ with Δ = H_g(x4)(x5, α̇) − H_g(x4*)(x5*, α̇),
  // so d/dt|z_g|² = 2 z_g'ż_g = −2 z_g'K_g z_g + 2 z_g' R̄(z_g3) A_g Δ. The paper prints the
  // last term without the 2.
  const sim::Scenario sc = section5();
  std::mt19937 rng(42);
  int paper_fails = 0;
  for (int law : {22, 24}) {
    ControlConfig c = sc.control;
    c.step1 = law;
    for (int k = 0; k < 200; ++k) {
      const ClState<double> s = random_state(rng);
      const double t = 70.0 * k / 200.0 + 0.017;
      const LoopPoint p = loop_point(sc, c, s, t);
      const Step1Result<A1> ra = step1(c, p.m, seeded(s, p.ds), seeded(p.ur, p.urd));
      const double got = ra.z_g.squaredNorm().derivatives()(0);
      const Step1Result<double>& r = p.e.s1;
      const Vec3<double> v_actual(s(idx::x5), r.v_g(1), r.v_g(2));
      const Vec3<double> delta =
          transverse::H_g(s(idx::x4), r.tv.f_g, r.tv.df_g_dalpha) * v_actual -
          H_g_bar(r.tv) * r.v_g;
      const double cross = r.z_g.dot(lie::rot_bar(r.z_g(2)) * transverse::A_g(r.tv.f_g) * delta);
      const double base = -2.0 * r.z_g.dot(c.K_g * r.z_g);
      const double scale = std::fabs(base) + std::fabs(cross);
      INFO("law " << law << " t " << t);
      REQUIRE(std::fabs(got - (base + 2 * cross)) <= kIdentityAbs + kIdentityRel * scale);
      if (std::fabs(got - (base + cross)) > 1e-3 * scale) ++paper_fails;
    }
  }
  REQUIRE(paper_fails > 300);  // the printed (42) is off at nearly every random state
}

TEST_CASE("(23) integrated: the first step alone on (11) gives |z_g(t)| = e^{-t}|z_g(5)|",
          "[control]") {
  // K_g = I: d/dt|z_g|² = −2|z_g|² on the flow of (11), for (22) and (24). Integrated over the
  // chart piece [5, 9) (one mode, μ = 1) by dopri5 at 1e-12: the relative error of |z_g| is
  // integration error, measured below 1e-11; 1e-8 leaves margin.
  namespace ode = boost::numeric::odeint;
  const sim::Scenario sc = section5();
  for (int law : {22, 24}) {
    ControlConfig c = sc.control;
    c.step1 = law;
    c.K_g = Eigen::Matrix3d::Identity();
    const int piece = sc.reference.piece_index(6.0);
    const Mode m = mode_for(c, sc.reference.u_r(6.0)(0));
    using V = std::array<double, kStateDim>;
    auto rhs = [&](const V& y, V& dy, double t) {
      const ClState<double> s = Eigen::Map<const ClState<double>>(y.data());
      const ClState<double> d = flow_11(c, m, s, sc.reference.u_r_piece(piece, t));
      for (int i = 0; i < kStateDim; ++i) dy[i] = d(i);
    };
    V y;
    for (int i = 0; i < kStateDim; ++i) y[i] = sc.initial(i);
    y[idx::xr] = 0.3;  // a pose error and a filter state away from zero
    y[idx::eta] = 0.4;
    auto zg_norm = [&](const V& yy, double t) {
      const ClState<double> s = Eigen::Map<const ClState<double>>(yy.data());
      return step1(c, m, s, sc.reference.u_r_piece(piece, t)).z_g.norm();
    };
    const double z0 = zg_norm(y, 5.0);
    double t = 5.0;
    for (double t1 : {5.5, 6.0, 7.0, 8.0, 8.9}) {
      ode::integrate_adaptive(ode::make_controlled(1e-12, 1e-12, ode::runge_kutta_dopri5<V>()), rhs,
                              y, t, t1, 1e-4);
      t = t1;
      const double expected = z0 * std::exp(-(t - 5.0));
      INFO("law " << law << " t " << t);
      REQUIRE(std::fabs(zg_norm(y, t) - expected) <= 1e-8 * expected);
    }
  }
}

TEST_CASE("autodiff x6*-dot equals the closed form of Sec. IV.C", "[control]") {
  // ẋ6* = −(Jb/m)(1 + J/Jb) θ̄̈ + k7 (Jb/m) ψ̇, with θ̄̈ = A B (1 − tanh²(B(θ − θ̄)))(θ̇ − θ̄̇),
  // θ̇ = x4 x5 and ψ̇ = −(m/Jb) x6 − (1 + J/Jb) θ̇ from (9). Rounding only: 1e-12 relative.
  const sim::Scenario sc = section5();
  const ControlConfig& c = sc.control;
  const double m = c.plant.m, J = c.plant.J, Jb = c.plant.Jb;
  std::mt19937 rng(26);
  for (int k = 0; k < 100; ++k) {
    const ClState<double> s = random_state(rng);
    const LoopPoint p = loop_point(sc, c, s, 0.37 * k);
    const double th_dot = s(idx::x4) * s(idx::x5);
    const double th = std::tanh(c.theta_B * (s(idx::x3) - s(idx::theta_bar)));
    const double thb_dot = c.theta_A * th;
    const double thb_ddot = c.theta_A * c.theta_B * (1 - th * th) * (th_dot - thb_dot);
    const double psi_dot = -(m / Jb) * s(idx::x6) - (1 + J / Jb) * th_dot;
    const double expected = -(Jb / m) * (1 + J / Jb) * thb_ddot + c.k7 * (Jb / m) * psi_dot;
    REQUIRE(std::fabs(p.e.x_star_dot(2) - expected) <= 1e-12 * (1 + std::fabs(expected)));
  }
}

TEST_CASE("evaluate_controller's shared W^-1 and alpha trig give bitwise today's per-step path",
          "[control]") {
  // evaluate_controller forms W_g^-1, W_xi^-1 once and hands the double pass's sin/cos of
  // alpha to the autodiff pass (chain rule only). The path without sharing: step1, drift,
  // step1 on autodiff with the state seeded by the drift and u_r by u_r-dot, step2, each with
  // its own inverse and trigonometry. Equality is bitwise: the same operations in the same
  // order, so any changed term (a wrong derivative of 2 alpha, a stale inverse) shows.
  const sim::Scenario sc = section5();
  ControlConfig c = sc.control;
  c.W_g << 1.0, 0.2, 0.0, 0.1, 0.5, 0.0, 0.0, 0.3, 0.02;   // not diagonal: a transposed
  c.W_xi << 2.0, 0.0, 0.1, 0.0, 1.0, 0.0, 0.4, 0.0, 0.05;  // inverse would show
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 10000; ++k) {
    const ClState<double> s = random_state(rng);
    const Vec3<double> ur(u(rng), u(rng), u(rng)), urd(u(rng), u(rng), u(rng));
    const Mode m = mode_for(c, ur(0));
    const ControlEval e = evaluate_controller(c, m, ur, urd, s, Saturation::kOff);
    const Step1Result<double> r = step1(c, m, s, ur);
    const ClState<double> d = drift(c, s, ur, r);
    const Step1Result<A1> ra = step1(c, m, seeded(s, d), seeded(ur, urd));
    const Vec3<double> xsd(ra.tv.x4_star.derivatives()(0), ra.v_g(0).derivatives()(0),
                           ra.x6_star.derivatives()(0));
    const Vec3<double> x456(s(idx::x4), s(idx::x5), s(idx::x6));
    const Step2Result<double> r2 = step2(c, x456, r.x_star(), xsd, s(idx::beta));
    for (int i = 0; i < 3; ++i) {
      REQUIRE(e.s1.v_g(i) == r.v_g(i));
      REQUIRE(e.x_star_dot(i) == xsd(i));
      REQUIRE(e.s2.v_xi(i) == r2.v_xi(i));
    }
    REQUIRE(e.drift == d);
  }
}
