#pragma once
// Toy objectives of known minimum for the branch and bound tests, each templated on the
// scalar (double, Interval, autodiff) and, for the MPFR checks, evaluated at a point in MPFR.
#include <mpfr.h>

#include <array>

#include "skateproof/bnb/cells.hpp"
#include "skateproof/scalar/autodiff.hpp"
#include "skateproof/scalar/interval.hpp"

namespace toys {

using skateproof::Interval;
using skateproof::lit;

constexpr mpfr_prec_t kPrec = 256;

// An MPFR number with its lifetime.
struct Mp {
  mpfr_t v;
  Mp() { mpfr_init2(v, kPrec); }
  explicit Mp(double x) : Mp() { mpfr_set_d(v, x, MPFR_RNDN); }
  ~Mp() { mpfr_clear(v); }
  Mp(const Mp&) = delete;
  Mp& operator=(const Mp&) = delete;
};

// (x − 1/3)² + (y + 0.2)² + 1 on [−1, 1]²: min 1 at (1/3, −0.2), inside.
struct Bowl {
  static constexpr double kMin = 1.0;
  template <typename T>
  T operator()(const std::array<T, 2>& v) const {
    const T a = v[0] - lit<T>(1.0) / lit<T>(3.0);
    const T b = v[1] + lit<T>(2.0) / lit<T>(10.0);
    return T(a * a + b * b + lit<T>(1.0));
  }
  // The exact value at the point (x, y) (to 256 bits).
  static void mp(mpfr_t out, const std::array<double, 2>& q) {
    Mp a(q[0]), b(q[1]), t;
    mpfr_set_ui(t.v, 1, MPFR_RNDN);
    mpfr_div_ui(t.v, t.v, 3, MPFR_RNDN);
    mpfr_sub(a.v, a.v, t.v, MPFR_RNDN);
    mpfr_set_ui(t.v, 2, MPFR_RNDN);
    mpfr_div_ui(t.v, t.v, 10, MPFR_RNDN);
    mpfr_add(b.v, b.v, t.v, MPFR_RNDN);
    mpfr_sqr(a.v, a.v, MPFR_RNDN);
    mpfr_sqr(b.v, b.v, MPFR_RNDN);
    mpfr_add(out, a.v, b.v, MPFR_RNDN);
    mpfr_add_ui(out, out, 1, MPFR_RNDN);
  }
  static skateproof::bnb::BoxDomain<2> domain() {
    return {{skateproof::bnb::Axis{Interval(-1.0), Interval(1.0)},
             skateproof::bnb::Axis{Interval(-1.0), Interval(1.0)}}};
  }
};

// cos x + cos y + cos(x + y) on [0, 2π]²: min −3/2 at x = y = 2π/3 and 4π/3 (inside).
struct Cosines {
  static constexpr double kMin = -1.5;
  template <typename T>
  T operator()(const std::array<T, 2>& v) const {
    using std::cos;
    return T(cos(v[0]) + cos(v[1]) + cos(T(v[0] + v[1])));
  }
  static void mp(mpfr_t out, const std::array<double, 2>& q) {
    Mp a(q[0]), b(q[1]), s;
    mpfr_add(s.v, a.v, b.v, MPFR_RNDN);
    mpfr_cos(a.v, a.v, MPFR_RNDN);
    mpfr_cos(b.v, b.v, MPFR_RNDN);
    mpfr_cos(s.v, s.v, MPFR_RNDN);
    mpfr_add(out, a.v, b.v, MPFR_RNDN);
    mpfr_add(out, out, s.v, MPFR_RNDN);
  }
  static skateproof::bnb::BoxDomain<2> domain() {
    const Interval tp = skateproof::interval_two_pi();
    return {{skateproof::bnb::Axis{Interval(0.0), tp}, skateproof::bnb::Axis{Interval(0.0), tp}}};
  }
};

// min(x + y², 3 − x) on [0.5, 2] × [−1, 1], two components: min 0.5 at (0.5, 0), on the
// boundary (where F_0 is increasing in x: Baumann's centre is the box's low end).
struct Edge {
  static constexpr double kMin = 0.5;
  template <typename T>
  std::array<T, 2> operator()(const std::array<T, 2>& v) const {
    return {T(v[0] + v[1] * v[1]), T(lit<T>(3.0) - v[0])};
  }
  static void mp(mpfr_t out, const std::array<double, 2>& q) {
    Mp x(q[0]), y(q[1]), b;
    mpfr_sqr(y.v, y.v, MPFR_RNDN);
    mpfr_add(out, x.v, y.v, MPFR_RNDN);
    mpfr_ui_sub(b.v, 3, x.v, MPFR_RNDN);
    mpfr_min(out, out, b.v, MPFR_RNDN);
  }
  static skateproof::bnb::BoxDomain<2> domain() {
    return {{skateproof::bnb::Axis{Interval(0.5), Interval(2.0)},
             skateproof::bnb::Axis{Interval(-1.0), Interval(1.0)}}};
  }
};

}  // namespace toys
