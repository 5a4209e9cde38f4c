// Analytic derivatives of (35)–(37), (39) against forward-mode autodiff at special and seeded
// random points; det H_ξ = ε5ε6/2; z_g = e ⟺ g̃ = f_g and z_ξ = 0 ⟺ ξ = h.
#include <catch2/catch.hpp>
#include <Eigen/LU>
#include <random>

#include "skateproof/scalar/autodiff.hpp"
#include "support/tolerances.hpp"
#include "skateproof/transverse/case.hpp"
#include "skateproof/transverse/first_subsystem.hpp"
#include "skateproof/transverse/second_subsystem.hpp"
#include "skateproof/transverse/transverse.hpp"

using namespace skateproof;
using skateproof::test::close;

namespace {

constexpr double kPi = 3.141592653589793;

struct Point {
  transverse::FcParams<double> p;
  double a1, a2, eta;
};

// Special points (α components at 0, π/2, π, 3π/2) for the paper's set, both μ and signs,
// then seeded random parameter sets and points.
std::vector<Point> points() {
  std::vector<Point> v;
  const double special[] = {0.0, kPi / 2, kPi, 3 * kPi / 2};
  for (double mu : {0.0, 1.0})
    for (double s : {1.0, -1.0})
      for (double a1 : special)
        for (double a2 : special)
          for (double eta : {-1.0, 0.0, 0.7})
            v.push_back({{0.15 * s, 2.0, 0.8 * s, 0.64, mu}, a1, a2, eta});
  std::mt19937_64 rng(37);
  std::uniform_real_distribution<double> ua(0.0, 2 * kPi), ue(-1.5, 1.5), up(0.05, 2.5);
  for (int i = 0; i < 200; ++i) {
    const double mu = (i % 2) ? 1.0 : 0.0;
    v.push_back({{ue(rng), up(rng), ue(rng), up(rng), mu}, ua(rng), ua(rng), ue(rng)});
  }
  return v;
}

using AD3 = AD<3, double>;

transverse::FcParams<AD3> lift(const transverse::FcParams<double>& p) {
  return transverse::fc_params_as<AD3>(p);
}

}  // namespace

TEST_CASE("∂f_c/∂α of (37) matches autodiff", "[transverse]") {
  for (const auto& pt : points()) {
    const AD3 a1 = ad_variable<3, double>(pt.a1, 0), a2 = ad_variable<3, double>(pt.a2, 1);
    const Vec4<AD3> f = f_c(lift(pt.p), a1, a2);
    const Mat42<double> d = df_c_dalpha(pt.p, pt.a1, pt.a2);
    const Vec4<double> fd = f_c(pt.p, pt.a1, pt.a2);
    for (int i = 0; i < 4; ++i) {
      CHECK(close(f(i).value(), fd(i)));  // cross-scalar: value part equals the double result
      CHECK(close(d(i, 0), f(i).derivatives()(0)));
      CHECK(close(d(i, 1), f(i).derivatives()(1)));
    }
  }
}

TEST_CASE("∂Ψ/∂f_c and ∂Ψ/∂η̄ of (36) match autodiff", "[transverse]") {
  using AD5 = AD<5, double>;
  for (const auto& pt : points()) {
    const Vec4<double> fc = f_c(pt.p, pt.a1, pt.a2);
    Vec4<AD5> fca;
    for (int i = 0; i < 4; ++i) fca(i) = ad_variable<5, double>(fc(i), i);
    const AD5 eta = ad_variable<5, double>(pt.eta, 4);
    const Vec4<AD5> r = transverse::Psi(fca, eta);
    const Mat4<double> j = transverse::dPsi_dfc(fc, pt.eta);
    const Vec4<double> je = transverse::dPsi_deta(fc, pt.eta);
    for (int i = 0; i < 4; ++i) {
      for (int k = 0; k < 4; ++k) CHECK(close(j(i, k), r(i).derivatives()(k)));
      CHECK(close(je(i), r(i).derivatives()(4)));
    }
  }
}

TEST_CASE("transverse_value(): chain rule for f_g and x4* matches autodiff of (35)",
          "[transverse]") {
  for (const auto& pt : points()) {
    const AD3 a1 = ad_variable<3, double>(pt.a1, 0), a2 = ad_variable<3, double>(pt.a2, 1),
              eta = ad_variable<3, double>(pt.eta, 2);
    const Vec4<AD3> f = transverse::Psi(f_c(lift(pt.p), a1, a2), eta);
    const transverse::TransverseValue<double> tv = transverse_value(pt.p, pt.a1, pt.a2, pt.eta);
    for (int i = 0; i < 3; ++i) {
      CHECK(close(tv.f_g(i), f(i).value()));
      CHECK(close(tv.df_g_dalpha(i, 0), f(i).derivatives()(0)));
      CHECK(close(tv.df_g_dalpha(i, 1), f(i).derivatives()(1)));
      CHECK(close(tv.df_g_deta(i), f(i).derivatives()(2)));
    }
    const AD3 x4 = f(3) + eta;  // x4* = f4 + η̄_r
    CHECK(close(tv.x4_star, x4.value()));
    CHECK(close(tv.dx4_dalpha(0), x4.derivatives()(0)));
    CHECK(close(tv.dx4_dalpha(1), x4.derivatives()(1)));
    CHECK(close(tv.dx4_deta, x4.derivatives()(2)));
  }
}

TEST_CASE("psi_value(): f_g, x4* and ∂f_g/∂η̄ match autodiff of (35)", "[transverse]") {
  // The α-derivative-free part of (35) that the Appendix suprema use, checked on its own (not
  // against transverse_value(), which shares its code); and H_g's first column (16) as H_g_e1.
  for (const auto& pt : points()) {
    const AD3 a1 = ad_variable<3, double>(pt.a1, 0), a2 = ad_variable<3, double>(pt.a2, 1),
              eta = ad_variable<3, double>(pt.eta, 2);
    const Vec4<AD3> f = transverse::Psi(f_c(lift(pt.p), a1, a2), eta);
    const transverse::PsiValue<double> v =
        psi_value(pt.p, transverse::fc_trig(pt.a1, pt.a2), pt.eta);
    for (int i = 0; i < 3; ++i) {
      CHECK(close(v.f_g(i), f(i).value()));
      CHECK(close(v.df_g_deta(i), f(i).derivatives()(2)));
    }
    CHECK(close(v.x4_star, f(3).value() + pt.eta));
    const Vec3<double> e1 = transverse::H_g_e1(v.x4_star, v.f_g);
    CHECK(close(e1(0), std::cos(f(2).value())));
    CHECK(close(e1(1), std::sin(f(2).value())));
    CHECK(close(e1(2), v.x4_star));
  }
}

TEST_CASE("h (39): dh/dβ matches autodiff and det H_ξ = ε5ε6/2", "[transverse]") {
  std::mt19937_64 rng(39);
  std::uniform_real_distribution<double> ub(-10.0, 10.0), ue(-2.0, 2.0);
  for (int i = 0; i < 500; ++i) {
    const transverse::HParams<double> hp{ue(rng), ue(rng)};
    const double beta = (i < 4) ? i * kPi / 2 : ub(rng);
    const AD<1, double> b = ad_variable<1, double>(beta, 0);
    const Vec3<AD<1, double>> ha =
        h_fn(transverse::HParams<AD<1, double>>{AD<1, double>(hp.eps5), AD<1, double>(hp.eps6)}, b);
    const Vec3<double> dh = dh_dbeta(hp, beta);
    for (int k = 0; k < 3; ++k) CHECK(close(dh(k), ha(k).derivatives()(0)));
    const double det = transverse::det3(transverse::H_xi(h_fn(hp, beta), dh));
    CHECK(close(det, hp.eps5 * hp.eps6 / 2));
  }
}

TEST_CASE("det3 agrees with Eigen's LU determinant", "[transverse]") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int i = 0; i < 200; ++i) {
    Mat3<double> m;
    for (int k = 0; k < 9; ++k) m(k / 3, k % 3) = u(rng);
    CHECK(close(transverse::det3(m), m.determinant(), 1e-12, 1e-12));
  }
}

TEST_CASE("z_g = e iff g̃ = f_g (15); z_ξ = 0 iff ξ = h (30)", "[transverse]") {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int i = 0; i < 200; ++i) {
    const Vec3<double> f(u(rng), u(rng), u(rng)), g(u(rng), u(rng), u(rng));
    const Vec3<double> z0 = transverse::z_g(f, f);
    for (int k = 0; k < 3; ++k) CHECK(std::fabs(z0(k)) <= 1e-15);
    // z_g • f_g = g̃, so z_g determines g̃: z_g = e forces g̃ = f_g.
    const Vec3<double> back = lie::se2_compose(transverse::z_g(g, f), f);
    for (int k = 0; k < 3; ++k) CHECK(close(back(k), g(k)));
    const Vec3<double> zx0 = transverse::z_xi(f, f);
    for (int k = 0; k < 3; ++k) CHECK(std::fabs(zx0(k)) <= 1e-15);
    const Vec3<double> backx = lie::chained_compose(transverse::z_xi(g, f), f);
    for (int k = 0; k < 3; ++k) CHECK(close(backx(k), g(k)));
  }
}

TEST_CASE("(27): ξ = (x̃4, x̃5 − x4* x̃6, x̃6)", "[transverse]") {
  std::mt19937_64 rng(27);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int i = 0; i < 200; ++i) {
    const Vec3<double> x(u(rng), u(rng), u(rng)), xs(u(rng), u(rng), u(rng));
    const Vec3<double> v = transverse::xi(x, xs);
    CHECK(close(v(0), x(0) - xs(0)));
    CHECK(close(v(1), (x(1) - xs(1)) - xs(0) * (x(2) - xs(2))));
    CHECK(close(v(2), x(2) - xs(2)));
  }
}

TEST_CASE("closed form det H̄_g = N(α)/(1 + w²)^{3/2} agrees with the determinant (19)",
          "[transverse]") {
  // The identity is proven in Coq (proofs/coq); this checks that the C++ transcriptions of
  // both sides agree, at the special and random points, to the double tolerance.
  for (const auto& pt : points()) {
    const double d = det_H_g_bar(pt.p, pt.a1, pt.a2, pt.eta);
    const double c = det_H_g_bar_closed(pt.p, pt.a1, pt.a2, pt.eta);
    CHECK(close(d, c, 1e-10, 1e-13));
  }
}

TEST_CASE("closed form N(α) H̄_g⁻¹: H̄_g · (N H̄_g⁻¹) = N(α) I", "[transverse]") {
  // A polynomial identity in the transverse values, so it holds at every point, singular
  // ones included. Each product entry sums three terms: the tolerance is relative to the sum
  // of their moduli (1e-12 of it covers a few dozen roundings of O(1) terms), and a wrong
  // cofactor leaves an error of the order of the sum itself.
  for (const auto& pt : points()) {
    const Mat3<double> h = H_g_bar(transverse_value(pt.p, pt.a1, pt.a2, pt.eta));
    const Mat3<double> m = H_g_bar_inverse_times_N(pt.p, pt.a1, pt.a2, pt.eta);
    const double n = det_H_g_bar_numerator(pt.p, pt.a1, pt.a2);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        double v = 0, scale = std::fabs(n);
        for (int k = 0; k < 3; ++k) {
          v += h(i, k) * m(k, j);
          scale += std::fabs(h(i, k) * m(k, j));
        }
        CHECK(std::fabs(v - (i == j ? n : 0.0)) <= 1e-12 * scale);
      }
  }
}

TEST_CASE("det H̄_g over an η̄ range is smallest in modulus at an end of the range", "[transverse]") {
  // det_H_g_bar_closed_ends underlies the certifier's search over α alone: for fixed α,
  // |det H̄_g| = |N(α)|/(1 + w²)^{3/2} with w affine in η̄, so its minimum over [η_lo, η_hi]
  // is at η_lo or η_hi. Checked on 201 η̄ per point; 1e-12 relative covers the rounding of
  // the O(1) terms (the sampled values include the ends themselves).
  for (const auto& pt : points()) {
    const double lo = pt.eta - 0.8, hi = pt.eta + 0.5;
    const auto ends = det_H_g_bar_closed_ends(pt.p, pt.a1, pt.a2, lo, hi);
    CHECK(close(ends[0], det_H_g_bar(pt.p, pt.a1, pt.a2, lo), 1e-10, 1e-13));
    CHECK(close(ends[1], det_H_g_bar(pt.p, pt.a1, pt.a2, hi), 1e-10, 1e-13));
    const double m = std::min(std::fabs(ends[0]), std::fabs(ends[1]));
    for (int i = 0; i <= 200; ++i) {
      const double eta = lo + (hi - lo) * i / 200.0;
      CHECK(std::fabs(det_H_g_bar_closed(pt.p, pt.a1, pt.a2, eta)) >= m * (1 - 1e-12));
    }
  }
}

TEST_CASE("Case: the cases of a set in output order, and f_c's parameters for each scalar",
          "[transverse][case]") {
  using transverse::Case;
  CHECK(transverse::cases({0, 1}, true) == std::vector<Case>{{0, 1}, {0, -1}, {1, 1}, {1, -1}});
  CHECK(transverse::cases({1}, false) == std::vector<Case>{{1, 1}});
  CHECK(transverse::cases({}, true).empty());
  // (s ε1, ε2, s ε3, ε4, μ), exactly (a sign change rounds nothing), for every scalar.
  const Case k{1, -1};
  const transverse::FcParams<double> d = k.fc_params(0.15, 2.0, 0.8, 0.64);
  CHECK(d.eps1 == -0.15);
  CHECK(d.eps2 == 2.0);
  CHECK(d.eps3 == -0.8);
  CHECK(d.eps4 == 0.64);
  CHECK(d.mu == 1.0);
  const transverse::FcParams<Interval> i = k.fc_params<Interval>(0.15, 2.0, 0.8, 0.64);
  CHECK((i.eps1.lower() == -0.15 && i.eps1.upper() == -0.15));
  CHECK((i.eps3.lower() == -0.8 && i.eps3.upper() == -0.8));
  const transverse::FcParams<AD3> a = k.fc_params<AD3>(0.15, 2.0, 0.8, 0.64);
  CHECK(a.eps1.value() == -0.15);
  CHECK(a.eps4.value() == 0.64);
  CHECK(a.eps4.derivatives().isZero(0));  // a parameter is a constant of the formula
  // And one formula on them agrees across scalars (the value part equals the double result).
  const Vec4<double> fd = f_c(d, 0.3, 1.1);
  const Vec4<AD3> fa = f_c(a, AD3(0.3), AD3(1.1));
  for (int r = 0; r < 4; ++r) CHECK(close(fa(r).value(), fd(r)));
}
