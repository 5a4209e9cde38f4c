// The pointwise coupling inequality of proofs/appendix-bounds.md §4, checked on the real
// controller (24) at 10⁴ random closed-loop states, including |z_g| up to 10⁴, and its
// sharpness: along the worst direction at the maximising (α, η̄) the ratio tends to 1.
#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "skateproof/appendix/coupling.hpp"
#include "skateproof/appendix/suprema.hpp"
#include "skateproof/control/controller.hpp"

namespace {

using namespace skateproof;
using namespace skateproof::appendix;

// Both sides are O(1)·|z|² sums of a few dozen double roundings; 1e-9 relative leaves
// orders of magnitude above roundoff (1e-16 × condition ≲ 1e4) and below any real slack.
constexpr double kRel = 1e-9;

// The Sec. V gains with the proven-regime ε5 (data/params/proven-regime.toml).
ControlConfig config() {
  ControlConfig c;
  c.transverse.eps1 = 0.15, c.transverse.eps2 = 2.0, c.transverse.eps3 = 0.8;
  c.transverse.eps4 = 0.64, c.transverse.eps5 = 0.04, c.transverse.eps6 = 0.6;
  c.step1 = 24;
  c.K_g = Eigen::Matrix3d::Identity();
  c.W_g = Eigen::Vector3d(1.0, 0.01, 0.01).asDiagonal();
  c.eps_g = 0.01;
  return c;
}

double u01(std::mt19937_64& g) { return double(g() >> 11) * 0x1.0p-53; }

struct Point {
  ClState<double> s;
  Vec3<double> u_r;
  Mode mode;
};

// A closed-loop state whose z_g is `z` (g_r arbitrary, g = g_r • z • f_g).
Point state_with_z(const ControlConfig& c, const Mode& m, double a1, double a2, double eta,
                   double eta_dot, const Vec3<double>& g_r, const Vec3<double>& z,
                   const Vec3<double>& u_r) {
  Point p;
  p.mode = m;
  p.u_r = u_r;
  p.s.setZero();
  p.s(idx::a1) = a1;
  p.s(idx::a2) = a2;
  p.s(idx::eta) = eta;
  p.s(idx::eta_dot) = eta_dot;
  p.s(idx::xr) = g_r(0), p.s(idx::yr) = g_r(1), p.s(idx::thr) = g_r(2);
  const transverse::TransverseValue<double> tv =
      transverse_value(fc_params<double>(c, m), a1, a2, eta);
  const Vec3<double> g = lie::se2_compose(g_r, lie::se2_compose(z, tv.f_g));
  p.s(idx::x1) = g(0), p.s(idx::x2) = g(1), p.s(idx::x3) = g(2);
  return p;
}

struct Coupling {
  double T4_per_x4;  // x5* · z_gᵀR̄A_g e3 (T4 / x̃4)
  double zKz, zq, e1Binv_r, kappa_pt, b, z;
  Step1Result<double> r;
};

Coupling coupling(const ControlConfig& c, const Point& p) {
  Coupling k;
  k.r = step1(c, p.mode, p.s, p.u_r);
  const Vec3<double>& z = k.r.z_g;
  const Vec3<double> ae3 = lie::rot_bar(z(2)) * transverse::A_g(k.r.tv.f_g) * Vec3<double>(0, 0, 1);
  k.T4_per_x4 = k.r.v_g(0) * z.dot(ae3);
  k.zKz = z.dot(c.K_g * z);
  k.zq = z.dot(k.r.q_g);
  k.e1Binv_r = (k.r.B_g.inverse() * (c.K_g * z + k.r.q_g))(0);
  const double sign = transverse::det3(H_g_bar(k.r.tv)) > 0 ? 1.0 : -1.0;
  const HgPoint<double> h =
      hg_point(fc_params<double>(c, p.mode), p.s(idx::a1), p.s(idx::a2), p.s(idx::eta), sign, 0.0);
  const auto br = kappa24_branches(h.inv, Mat3<double>(c.W_g), 1.0 / c.W_g(0, 0));
  k.kappa_pt = std::max(br[0], br[1]);
  k.b = b_norm(h.inv, Mat3<double>(c.W_g));
  k.z = z.norm();
  return k;
}

}  // namespace

TEST_CASE("coupling: |T4| <= |x4~| [kappa(zKz + |z q|) + (sqrt(eps_g)/2)|b||e1 B^-1 r|]",
          "[appendix]") {
  const ControlConfig c = config();
  const double M = 1.6126, M3 = 1.0772, E = 0.89, ed = 0.655;
  const ClassConstants cls{Interval(M), Interval(M3), Interval(ed), Interval(1.0)};
  std::mt19937_64 gen(20261216);
  int n = 0;
  double worst_main = 0;
  for (int i = 0; i < 10000; ++i) {
    const int mu = int(gen() & 1u);
    const double sg = (gen() & 2u) ? 1.0 : -1.0;
    const Mode m{sg * c.transverse.eps1, sg * c.transverse.eps3, double(mu)};
    const double a1 = 2 * M_PI * u01(gen), a2 = 2 * M_PI * u01(gen);
    const double eta = E * (2 * u01(gen) - 1), eta_dot = ed * (2 * u01(gen) - 1);
    // |z_g| log-uniform in [1e-3, 1e4], random direction and heading.
    const double mag = std::pow(10.0, -3 + 7 * u01(gen));
    Vec3<double> dir(2 * u01(gen) - 1, 2 * u01(gen) - 1, 2 * u01(gen) - 1);
    const Vec3<double> z = mag * dir.normalized();
    const Vec3<double> g_r(4 * u01(gen) - 2, 4 * u01(gen) - 2, 2 * M_PI * u01(gen));
    Vec3<double> u_r(2 * u01(gen) - 1, 2 * u01(gen) - 1, 0);
    u_r *= std::min(1.0, M / u_r.norm()) * u01(gen);
    u_r(2) = std::min(M3, std::sqrt(std::max(0.0, M * M - u_r.squaredNorm()))) * (2 * u01(gen) - 1);
    const Point p = state_with_z(c, m, a1, a2, eta, eta_dot, g_r, z, u_r);
    const Coupling k = coupling(c, p);
    REQUIRE(k.z == Approx(mag).epsilon(1e-9));
    // §4: the pointwise inequality, with the exact zᵀq and e1ᵀB⁻¹r.
    const double rhs = k.kappa_pt * (k.zKz + std::fabs(k.zq)) +
                       std::sqrt(c.eps_g) / 2 * k.b * std::fabs(k.e1Binv_r);
    CHECK(std::fabs(k.T4_per_x4) <= rhs * (1 + kRel) + 1e-300);
    // §4: zᵀq_g has no part quadratic in z_g, and §6 bounds it and e1ᵀB⁻¹r.
    const transverse::TransverseValue<double>& tv = k.r.tv;
    CHECK(std::fabs(k.zq) <= k.z * q0_bound(tv, cls) * (1 + kRel));
    const double sign = transverse::det3(H_g_bar(tv)) > 0 ? 1.0 : -1.0;
    const HgPoint<double> h = hg_point(fc_params<double>(c, m), a1, a2, eta, sign, 0.0);
    const double r1 = h.inv.row(0).norm();
    const double beta1_over_b = r1 * (A_g_norm(tv) * 1.0 + M3);
    const double beta0_over_b = r1 * feed_forward(tv, cls);
    CHECK(std::fabs(k.e1Binv_r) <= (beta1_over_b * k.z + beta0_over_b) * (1 + kRel));
    if (k.z >= 1e3)
      worst_main = std::max(worst_main, std::fabs(k.T4_per_x4) / (k.kappa_pt * k.zKz));
    ++n;
  }
  CHECK(n == 10000);
  // For |z_g| ≥ 10³ the main term dominates: the ratio to κ(α, η̄) zᵀK_g z stays near 1 or
  // below (the lower-order terms are O(1/|z_g|) relative to it).
  CHECK(worst_main < 1.01);
}

TEST_CASE("coupling: kappa is attained, the ratio tends to 1 along the worst direction",
          "[appendix]") {
  const ControlConfig c = config();
  // A maximiser of κ(α, η̄) for |η̄| <= 0.89 found by `bounds` (μ = 1, sign +): any point
  // works for the limit; this one makes the limit the campaign's κ ≈ 10.06.
  const Mode m{c.transverse.eps1, c.transverse.eps3, 1.0};
  const double a1 = 2.7615, a2 = 0.8286, eta = -0.89;
  const transverse::TransverseValue<double> tv =
      transverse_value(fc_params<double>(c, m), a1, a2, eta);
  const Mat3<double> H = H_g_bar(tv), Hi = H.inverse();
  const Eigen::Vector3d w_half = c.W_g.diagonal().cwiseSqrt();
  const Eigen::Vector3d a = Eigen::Vector3d(1, 0, 0).cwiseQuotient(w_half);
  const Eigen::Vector3d b = w_half.cwiseProduct(Hi.col(2));
  const Eigen::Matrix3d S = (a * b.transpose() + b * a.transpose()) / 2;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(S);
  const Eigen::Vector3d ev = es.eigenvalues();
  const int k = std::fabs(ev(0)) > std::fabs(ev(2)) ? 0 : 2;
  const Eigen::Vector3d u_star = es.eigenvectors().col(k);
  const double kappa = std::fabs(ev(k));
  CHECK(kappa == Approx((a.norm() * b.norm() + std::fabs(a.dot(b))) / 2).epsilon(1e-12));
  CHECK(kappa > 10.0);
  for (double s : {1.0, 10.0, 100.0, 1000.0}) {
    // u = W^{-1/2}B_gᵀz = s u*: z = R̄(z3) A_g⁻ᵀ H̄⁻ᵀ W^{1/2} s u*, z3 its third component.
    const Eigen::Vector3d v = transverse::A_g(tv.f_g).transpose().inverse() * Hi.transpose() *
                              w_half.cwiseProduct(s * u_star);
    const Eigen::Vector3d z = lie::rot_bar(v(2)) * v;
    // u_r = 0 and η̄̇ = 0: q_g = 0, so only the ε_g terms ([A]'s |u|²/(|u|² + ε_g) and [B])
    // separate the ratio from 1, both by O(ε_g/|u|²).
    const Point p =
        state_with_z(c, m, a1, a2, eta, 0.0, Vec3<double>::Zero(), z, Vec3<double>::Zero());
    const Coupling cp = coupling(c, p);
    const double ratio = std::fabs(cp.T4_per_x4) / (kappa * cp.zKz);
    CHECK(std::fabs(1 - ratio) <= 0.01 / (s * s));
    if (s == 1000.0) CHECK(std::fabs(1 - ratio) < 1e-8);
  }
}

// proofs/appendix-bounds.md §4, "η̄ at the ends": H̄_g⁻¹e3 = (A d^{3/2}, B d, C d)/N(α) with
// A, B, C functions of α only (d = 1 + w², w = f_c3 + η̄ f_c1), so that κ(α, ·) is largest at
// an end of [−E, E] when (W_g)₁₁(W_g⁻¹)₁₁ ≤ 25, and |f_12| (convex in η̄) too. Dense η̄
// sampling at many α, every case, several W_g: never above the larger end value.
TEST_CASE("coupling: the eta_bar-end reduction of kappa (24) and |f_12|", "[appendix]") {
  const ControlConfig c = config();
  std::mt19937_64 gen(20261218);
  // Diagonal W_g of Sec. V, a full one with W11 (W^-1)11 ≈ 2, and one near the limit 25.
  std::vector<Mat3<double>> Ws;
  Ws.push_back(c.W_g);
  Mat3<double> W1;
  W1 << 1.0, 0.05, -0.03, 0.05, 0.02, 0.004, -0.03, 0.004, 0.015;
  Ws.push_back(W1);
  Mat3<double> W2;  // W11 (W^-1)11 = 1/(1 − ρ²) with ρ = 0.979: ≈ 24.0
  W2 << 1.0, 0.979 * 0.1, 0.0, 0.979 * 0.1, 0.01, 0.0, 0.0, 0.0, 0.01;
  Ws.push_back(W2);
  for (const Mat3<double>& W : Ws) {
    const double w11_inv = W.inverse()(0, 0);
    REQUIRE(W(0, 0) * w11_inv <= 25.0);
    REQUIRE(eta_end_reducible(Quantity::kKappa24, W));
  }
  int checked = 0;
  double closed_err = 0;
  for (int i = 0; i < 2000; ++i) {
    const int mu = int(gen() & 1u);
    const double sg = (gen() & 2u) ? 1.0 : -1.0;
    const Mode m{sg * c.transverse.eps1, sg * c.transverse.eps3, double(mu)};
    const transverse::FcParams<double> p = fc_params<double>(c, m);
    const double a1 = 2 * M_PI * u01(gen), a2 = 2 * M_PI * u01(gen);
    const double E = i % 2 ? 0.89 : 1.0;
    const transverse::FcTrig<double> t = transverse::fc_trig(a1, a2);
    const Vec4<double> fc = f_c(p, t);
    const Mat42<double> dfc = df_c_dalpha(p, a1, a2);
    const double N = det_H_g_bar_numerator(p, t), sign = N > 0 ? 1.0 : -1.0;
    // The α-only factors: a = ∂f_c1/∂α, b = ∂f_c4/∂α.
    const double A = dfc(0, 0) * dfc(3, 1) - dfc(0, 1) * dfc(3, 0);
    const double B = dfc(3, 1) - dfc(0, 1) * fc(2), C = dfc(0, 0) * fc(2) - dfc(3, 0);
    // The first row, ((P + η̄Q)√d, −(a × c)√d, A d^{3/2})/N, c = ∂f_c3/∂α (no reduction).
    const auto cross = [&](int r, int s) { return dfc(r, 0) * dfc(s, 1) - dfc(r, 1) * dfc(s, 0); };
    const double P = cross(3, 2), Q = cross(3, 0) + fc(0) * cross(0, 2);
    auto at = [&](double eta, const Mat3<double>& W, double w11_inv) {
      const HgPoint<double> h = hg_point(p, a1, a2, eta, sign, 0.0);
      const double w = fc(2) + eta * fc(0), d = 1 + w * w, sd = std::sqrt(d);
      const Vec3<double> closed(A * d * sd / N, B * d / N, C * d / N);
      closed_err = std::max(closed_err, (closed - h.inv.col(2)).norm() / closed.norm());
      const Vec3<double> row1((P + eta * Q) * sd / N, -cross(0, 2) * sd / N, A * d * sd / N);
      closed_err = std::max(closed_err, (row1 - h.inv.row(0).transpose()).norm() / row1.norm());
      const auto br = kappa24_branches(h.inv, W, w11_inv);
      return std::array<double, 2>{std::max(br[0], br[1]), std::hypot(h.tv.f_g(0), h.tv.f_g(1))};
    };
    for (const Mat3<double>& W : Ws) {
      const double w11_inv = W.inverse()(0, 0);
      const auto lo = at(-E, W, w11_inv), hi = at(E, W, w11_inv);
      for (int k = 1; k < 200; ++k) {
        const auto v = at(-E + 2 * E * k / 200.0, W, w11_inv);
        // Sums of a few dozen roundings of O(κ) terms: 1e-12 relative is far above them.
        CHECK(v[0] <= std::max(lo[0], hi[0]) * (1 + 1e-12));
        CHECK(v[1] <= std::max(lo[1], hi[1]) * (1 + 1e-12));
        ++checked;
      }
    }
  }
  CHECK(checked == 2000 * 3 * 199);
  CHECK(closed_err < 1e-9);  // the closed form of H̄_g⁻¹e3 (relative, conditioning ≲ 1e4)
}

// The condition matters: for W11 (W⁻¹)11 > 25 the end reduction of κ is not claimed, and
// suprema() falls back to the search over (α, η̄).
TEST_CASE("coupling: no eta_bar-end reduction of kappa beyond W11 (W^-1)11 = 25", "[appendix]") {
  Mat3<double> W;  // ρ = 0.99: W11 (W^-1)11 = 1/(1 − ρ²) ≈ 50.3
  W << 1.0, 0.099, 0.0, 0.099, 0.01, 0.0, 0.0, 0.0, 0.01;
  CHECK(!eta_end_reducible(Quantity::kKappa24, W));
  CHECK(eta_end_reducible(Quantity::kF12, W));
  CHECK(!eta_end_reducible(Quantity::kX4, Mat3<double>::Identity()));
  CHECK(!eta_end_reducible(Quantity::kInvHg, Mat3<double>::Identity()));
}
