// Interval as an Eigen scalar: fixed-size matrix arithmetic and AutoDiffScalar over
// intervals enclose the exact values (computed with MPFR) at sampled points.
#include "skateproof/scalar/interval_eigen.hpp"

#include <mpfr.h>

#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <random>
#include <unsupported/Eigen/AutoDiff>

namespace {

using skateproof::Interval;
using Mat3 = Eigen::Matrix<Interval, 3, 3>;
using Vec2 = Eigen::Matrix<Interval, 2, 1>;
using AD2 = Eigen::AutoDiffScalar<Vec2>;

constexpr std::uint64_t kSeed = 0x1e1e2018ull;

struct Mp {
  mpfr_t v;
  explicit Mp(mpfr_prec_t prec = 600) { mpfr_init2(v, prec); }
  ~Mp() { mpfr_clear(v); }
  Mp(const Mp&) = delete;
  Mp& operator=(const Mp&) = delete;
};

bool contains(const Interval& i, const mpfr_t v) {
  return mpfr_cmp_d(v, i.lower()) >= 0 && mpfr_cmp_d(v, i.upper()) <= 0;
}

double pick(const Interval& x, std::mt19937_64& g) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double t = u(g);
  const double p = x.lower() * (1.0 - t) + x.upper() * t;
  return p < x.lower() ? x.lower() : (p > x.upper() ? x.upper() : p);
}

// Exact 3x3 determinant of doubles of moderate exponent range (600 bits hold every
// product of three doubles in [2^-40, 2^4] and their sums exactly).
void exact_det(const double m[3][3], mpfr_t out) {
  Mp t, u;
  mpfr_set_zero(out, 1);
  const int perm[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {1, 0, 2}, {2, 1, 0}};
  for (int p = 0; p < 6; ++p) {
    mpfr_set_d(t.v, m[0][perm[p][0]], MPFR_RNDN);
    mpfr_mul_d(t.v, t.v, m[1][perm[p][1]], MPFR_RNDN);
    mpfr_mul_d(t.v, t.v, m[2][perm[p][2]], MPFR_RNDN);
    if (p < 3) {
      mpfr_add(out, out, t.v, MPFR_RNDN);
    } else {
      mpfr_sub(out, out, t.v, MPFR_RNDN);
    }
  }
}

// What an atan rule for AutoDiffScalar looks like (Eigen 3.4 has none): d atan = dx/(1+x²),
// with the value computed by an unqualified call after `using std::atan`, as Eigen does.
AD2 ad_atan(const AD2& x) {
  using std::atan;
  using Scalar = Interval;
  return AD2(atan(x.value()),
             x.derivatives() * (Scalar(1) / (Scalar(1) + Eigen::numext::abs2(x.value()))));
}

}  // namespace

TEST_CASE("Matrix<Interval,3,3>: product and determinant enclose exact values", "[interval]") {
  std::mt19937_64 g(kSeed);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  std::uniform_real_distribution<double> w(0.0, 1e-3);
  long bad = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Mat3 a;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        const double lo = u(g);
        a(i, j) = Interval(lo, lo + w(g));
      }
    }
    const Mat3 prod = a * a.transpose() + 2.0 * a;
    const Interval det = a.determinant();
    const Eigen::Matrix<Interval, 3, 1> av = a * Eigen::Matrix<Interval, 3, 1>(1.0, -0.5, 0.25);
    for (int s = 0; s < 4; ++s) {
      double m[3][3];
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) m[i][j] = pick(a(i, j), g);
      }
      Mp e, t;
      exact_det(m, e.v);
      if (!contains(det, e.v)) ++bad;
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
          mpfr_set_d(e.v, 2.0 * m[i][j], MPFR_RNDN);
          for (int k = 0; k < 3; ++k) {
            mpfr_set_d(t.v, m[i][k], MPFR_RNDN);
            mpfr_mul_d(t.v, t.v, m[j][k], MPFR_RNDN);
            mpfr_add(e.v, e.v, t.v, MPFR_RNDN);
          }
          if (!contains(prod(i, j), e.v)) ++bad;
        }
        mpfr_set_d(e.v, m[i][0], MPFR_RNDN);
        mpfr_set_d(t.v, m[i][1], MPFR_RNDN);
        mpfr_div_2ui(t.v, t.v, 1, MPFR_RNDN);
        mpfr_sub(e.v, e.v, t.v, MPFR_RNDN);
        mpfr_set_d(t.v, m[i][2], MPFR_RNDN);
        mpfr_div_2ui(t.v, t.v, 2, MPFR_RNDN);
        mpfr_add(e.v, e.v, t.v, MPFR_RNDN);
        if (!contains(av(i), e.v)) ++bad;
      }
    }
  }
  CHECK(bad == 0);
  // Integer and double scalars promote to exact point intervals.
  const Mat3 id = Mat3::Identity() * 2 + 0.5 * Mat3::Identity();
  CHECK(id(1, 1).lower() == 2.5);
  CHECK(id(1, 1).upper() == 2.5);
  CHECK(id(0, 1).upper() == 0.0);
  // squaredNorm goes through abs2 = sqr: tight at intervals containing 0.
  const Eigen::Matrix<Interval, 2, 1> v(Interval(-1.0, 1.0), Interval(2.0));
  CHECK(v.squaredNorm().lower() == 4.0);
  CHECK(v.squaredNorm().upper() == 5.0);
}

TEST_CASE("AutoDiffScalar over Interval dispatches to skateproof's functions", "[interval]") {
  const Interval x(0.3, 0.31);
  const AD2 ax(x, 2, 0);
  const Interval ex[2] = {sin(x), cos(x)};
  const AD2 s = sin(ax);
  const AD2 c = cos(ax);
  const AD2 r = sqrt(ax);
  const AD2 t = ad_atan(ax);
  // Same bounds as the direct calls: Eigen's unqualified sin(x.value()) found ours.
  CHECK(s.value().lower() == ex[0].lower());
  CHECK(s.value().upper() == ex[0].upper());
  CHECK(c.derivatives()(0).lower() == (-ex[0]).lower());
  CHECK(c.value().upper() == ex[1].upper());
  CHECK(r.value().lower() == sqrt(x).lower());
  CHECK(t.value().lower() == atan(x).lower());
  CHECK(t.value().upper() == atan(x).upper());
}

TEST_CASE("AutoDiffScalar over Interval: value and derivatives enclose the truth", "[interval]") {
  // f(x, y) = sin x · cos y + atan(x y) + x^(3/2) · sqrt(y)   (x, y > 0)
  // ∂f/∂x = cos x cos y + y/(1 + x²y²) + (3/2) sqrt(x) sqrt(y)
  // ∂f/∂y = -sin x sin y + x/(1 + x²y²) + x^(3/2) / (2 sqrt(y))
  std::mt19937_64 g(kSeed + 1);
  std::uniform_real_distribution<double> u(0.05, 6.0);
  std::uniform_real_distribution<double> w(0.0, 1e-2);
  long bad = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const double xl = u(g);
    const double yl = u(g);
    const Interval xi(xl, xl + w(g));
    const Interval yi(yl, yl + w(g));
    const AD2 x(xi, 2, 0);
    const AD2 y(yi, 2, 1);
    const AD2 f = sin(x) * cos(y) + ad_atan(x * y) + x * sqrt(x) * sqrt(y);
    for (int s = 0; s < 3; ++s) {
      const double px = pick(xi, g);
      const double py = pick(yi, g);
      Mp X(200), Y(200), a(200), b(200), c(200), v(200), dx(200), dy(200), p32(200), sy(200);
      mpfr_set_d(X.v, px, MPFR_RNDN);
      mpfr_set_d(Y.v, py, MPFR_RNDN);
      mpfr_sqrt(p32.v, X.v, MPFR_RNDN);
      mpfr_mul(p32.v, p32.v, X.v, MPFR_RNDN);  // x^(3/2)
      mpfr_sqrt(sy.v, Y.v, MPFR_RNDN);
      // value
      mpfr_sin(a.v, X.v, MPFR_RNDN);
      mpfr_cos(b.v, Y.v, MPFR_RNDN);
      mpfr_mul(v.v, a.v, b.v, MPFR_RNDN);
      mpfr_mul(c.v, X.v, Y.v, MPFR_RNDN);
      mpfr_atan(a.v, c.v, MPFR_RNDN);
      mpfr_add(v.v, v.v, a.v, MPFR_RNDN);
      mpfr_mul(b.v, p32.v, sy.v, MPFR_RNDN);
      mpfr_add(v.v, v.v, b.v, MPFR_RNDN);
      if (!contains(f.value(), v.v)) ++bad;
      // 1/(1 + x²y²) into c
      mpfr_sqr(c.v, c.v, MPFR_RNDN);
      mpfr_add_ui(c.v, c.v, 1, MPFR_RNDN);
      mpfr_ui_div(c.v, 1, c.v, MPFR_RNDN);
      // ∂f/∂x
      mpfr_cos(a.v, X.v, MPFR_RNDN);
      mpfr_cos(b.v, Y.v, MPFR_RNDN);
      mpfr_mul(dx.v, a.v, b.v, MPFR_RNDN);
      mpfr_mul(a.v, Y.v, c.v, MPFR_RNDN);
      mpfr_add(dx.v, dx.v, a.v, MPFR_RNDN);
      mpfr_mul(a.v, X.v, Y.v, MPFR_RNDN);
      mpfr_sqrt(a.v, a.v, MPFR_RNDN);
      mpfr_mul_ui(a.v, a.v, 3, MPFR_RNDN);
      mpfr_div_2ui(a.v, a.v, 1, MPFR_RNDN);
      mpfr_add(dx.v, dx.v, a.v, MPFR_RNDN);
      if (!contains(f.derivatives()(0), dx.v)) ++bad;
      // ∂f/∂y
      mpfr_sin(a.v, X.v, MPFR_RNDN);
      mpfr_sin(b.v, Y.v, MPFR_RNDN);
      mpfr_mul(dy.v, a.v, b.v, MPFR_RNDN);
      mpfr_neg(dy.v, dy.v, MPFR_RNDN);
      mpfr_mul(a.v, X.v, c.v, MPFR_RNDN);
      mpfr_add(dy.v, dy.v, a.v, MPFR_RNDN);
      mpfr_div(a.v, p32.v, sy.v, MPFR_RNDN);
      mpfr_div_2ui(a.v, a.v, 1, MPFR_RNDN);
      mpfr_add(dy.v, dy.v, a.v, MPFR_RNDN);
      if (!contains(f.derivatives()(1), dy.v)) ++bad;
    }
  }
  CHECK(bad == 0);
}

TEST_CASE("Matrix of AutoDiffScalar<Interval>: determinant and its gradient", "[interval]") {
  // det [[cos a, -sin b], [sin a, cos b]] = cos a cos b + sin a sin b = cos(a - b);
  // ∂/∂a = -sin(a - b), ∂/∂b = sin(a - b).
  const Interval ai(0.7, 0.7001);
  const Interval bi(0.2, 0.2002);
  const AD2 a(ai, 2, 0);
  const AD2 b(bi, 2, 1);
  Eigen::Matrix<AD2, 2, 2> m;
  m << cos(a), -sin(b), sin(a), cos(b);
  const AD2 d = m.determinant();
  // Products of AD matrices, and scaling by int and double literals, compile and agree.
  const Eigen::Matrix<AD2, 2, 2> mm = m * m.transpose();
  const Eigen::Matrix<AD2, 2, 2> m2 = 0.5 * (m * 2) + m * 1.5;
  // mm = m mᵀ has mm(0,0) = cos²a + sin²b; m2 = 2.5 m.
  std::mt19937_64 g(kSeed + 2);
  long bad = 0;
  for (int s = 0; s < 200; ++s) {
    Mp e(200), t(200);
    mpfr_set_d(e.v, pick(ai, g), MPFR_RNDN);
    mpfr_set_d(t.v, pick(bi, g), MPFR_RNDN);
    {
      Mp sa(200), sb(200);
      mpfr_cos(sa.v, e.v, MPFR_RNDN);
      mpfr_sqr(sa.v, sa.v, MPFR_RNDN);
      mpfr_sin(sb.v, t.v, MPFR_RNDN);
      mpfr_mul_d(sb.v, sb.v, -2.5, MPFR_RNDN);
      if (!contains(m2(0, 1).value(), sb.v)) ++bad;
      mpfr_sin(sb.v, t.v, MPFR_RNDN);
      mpfr_sqr(sb.v, sb.v, MPFR_RNDN);
      mpfr_add(sa.v, sa.v, sb.v, MPFR_RNDN);
      if (!contains(mm(0, 0).value(), sa.v)) ++bad;
    }
    mpfr_sub(e.v, e.v, t.v, MPFR_RNDN);
    mpfr_cos(t.v, e.v, MPFR_RNDN);
    if (!contains(d.value(), t.v)) ++bad;
    mpfr_sin(t.v, e.v, MPFR_RNDN);
    if (!contains(d.derivatives()(1), t.v)) ++bad;
    mpfr_neg(t.v, t.v, MPFR_RNDN);
    if (!contains(d.derivatives()(0), t.v)) ++bad;
  }
  CHECK(bad == 0);
}
