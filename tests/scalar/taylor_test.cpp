// Series<C> (scalar/taylor.hpp): the recurrences against known Taylor series (exact rational
// coefficients, enclosed with MPFR by interval_ratio) and containment of identities on
// interval coefficients.
#include <catch2/catch.hpp>

#include <cmath>

#include "skateproof/scalar/taylor.hpp"

using skateproof::Interval;
using skateproof::interval_ratio;
using skateproof::Series;
using skateproof::SeriesOrder;
using IS = Series<Interval>;

namespace {

// The exact rational p/q lies in x: its MPFR enclosure is inside x.
bool holds_ratio(const Interval& x, long p, long q) {
  return boost::numeric::subset(interval_ratio(p, q), x);
}
bool holds(const Interval& x, double v) { return x.lower() <= v && v <= x.upper(); }

long factorial(int k) {
  long f = 1;
  for (int i = 2; i <= k; ++i) f *= i;
  return f;
}

}  // namespace

TEST_CASE("series: sin, cos of tau are the exact Taylor series", "[taylor]") {
  const SeriesOrder order(12);
  const IS t = IS::variable(Interval(0.0));
  const auto sc = sin_cos(t);
  for (int k = 0; k <= 12; ++k) {
    const long sgn = (k / 2) % 2 == 0 ? 1 : -1;
    INFO("k = " << k << ": sin " << sc.s[k] << ", cos " << sc.c[k]);
    if (k % 2 == 1) {
      CHECK(holds_ratio(sc.s[k], sgn, factorial(k)));
      CHECK(sc.c[k].lower() == 0.0);
      CHECK(sc.c[k].upper() == 0.0);
    } else {
      CHECK(holds_ratio(sc.c[k], sgn, factorial(k)));
      CHECK(sc.s[k].upper() == 0.0);
    }
    CHECK(width(sc.s[k]) < 1e-15);
    CHECK(width(sc.c[k]) < 1e-15);
  }
}

TEST_CASE("series: 1/(1 - tau), sqrt(1 + tau), atan, tanh", "[taylor]") {
  const SeriesOrder order(9);
  const IS t = IS::variable(Interval(0.0));
  const IS geo = 1.0 / (1.0 - t);
  for (int k = 0; k <= 9; ++k) CHECK(holds(geo[k], 1.0));
  // sqrt(1 + τ): binomial(1/2, k) = p/q exactly.
  const long p[] = {1, 1, -1, 1, -5, 7, -21, 33, -429, 715};
  const long q[] = {1, 2, 8, 16, 128, 256, 1024, 2048, 32768, 65536};
  const IS r = sqrt(1.0 + t);
  for (int k = 0; k <= 9; ++k) {
    INFO("sqrt k = " << k << ": " << r[k]);
    CHECK(holds_ratio(r[k], p[k], q[k]));
  }
  // atan τ = τ − τ³/3 + τ⁵/5 − ...; tanh τ = τ − τ³/3 + 2τ⁵/15 − 17τ⁷/315 + 62τ⁹/2835.
  const IS a = atan(t), th = tanh(t);
  for (int k = 0; k <= 9; ++k) {
    INFO("k = " << k << ": atan " << a[k] << ", tanh " << th[k]);
    if (k % 2 == 0) {
      CHECK(holds(a[k], 0.0));
      CHECK(holds(th[k], 0.0));
    } else {
      CHECK(holds_ratio(a[k], (k / 2) % 2 == 0 ? 1 : -1, k));
    }
  }
  CHECK(holds_ratio(th[1], 1, 1));
  CHECK(holds_ratio(th[3], -1, 3));
  CHECK(holds_ratio(th[5], 2, 15));
  CHECK(holds_ratio(th[7], -17, 315));
  CHECK(holds_ratio(th[9], 62, 2835));
  // cosh τ = 1 + τ²/2 + τ⁴/24 + ...
  const IS ch = cosh(t);
  for (int k = 0; k <= 8; k += 2) CHECK(holds_ratio(ch[k], 1, factorial(k)));
  CHECK(holds(ch[3], 0.0));
  // A wrong coefficient is caught: the enclosure of tanh's τ⁵ coefficient misses 1/15.
  CHECK_FALSE(holds_ratio(th[5], 1, 15));
}

TEST_CASE("series: identities hold on interval coefficients (containment)", "[taylor]") {
  const SeriesOrder order(10);
  // a(τ) with wide interval coefficients, as in a validated step from a box.
  IS a;
  a[0] = Interval(0.6, 0.7);
  a[1] = Interval(-1.1, -0.9);
  a[2] = Interval(0.2, 0.25);
  a[3] = Interval(-0.01, 0.01);
  const auto sc = sin_cos(a);
  const IS one = sqr(sc.s) + sqr(sc.c);
  CHECK(holds(one[0], 1.0));
  for (int k = 1; k <= 10; ++k) CHECK(holds(one[k], 0.0));
  IS b = 2.0 + sqr(a);
  const IS back = (a / b) * b;
  const IS root = sqr(sqrt(b));
  for (int k = 0; k <= 10; ++k) {
    CHECK(holds(back[k] - a[k], 0.0));
    CHECK(holds(root[k] - b[k], 0.0));
  }
  // tanh' = 1 − tanh²: the series of d/dτ tanh(a) equals a' (1 − tanh² a) coefficient-wise.
  const IS th = tanh(a);
  IS da, dth;
  for (int k = 0; k < 10; ++k) {
    da[k] = Interval(double(k + 1)) * a[k + 1];
    dth[k] = Interval(double(k + 1)) * th[k + 1];
  }
  const IS rhs = da * (1.0 - sqr(th));
  for (int k = 0; k < 10; ++k) CHECK(holds(dth[k] - rhs[k], 0.0));
}

TEST_CASE("series: double coefficients agree with the interval ones", "[taylor]") {
  const SeriesOrder order(8);
  using DS = Series<double>;
  const DS t = DS::variable(0.3);
  const DS f = sin(t) * tanh(t) / (1.0 + sqr(t)) + atan(t);
  const IS ti = IS::variable(Interval(0.3));
  const IS fi = sin(ti) * tanh(ti) / (1.0 + sqr(ti)) + atan(ti);
  for (int k = 0; k <= 8; ++k) {
    INFO("k = " << k << ": " << f[k] << " in " << fi[k]);
    CHECK(holds(fi[k], f[k]));
    CHECK(width(fi[k]) < 1e-13);
  }
  // Operands of different orders are a bug, not a silent truncation.
  DS shorter = [] {
    const SeriesOrder o(3);
    return DS(1.0);
  }();
  CHECK_THROWS_AS(shorter + t, std::logic_error);
}
