// The interval layer's own promises (interval.hpp): the rounding-mode checks read MXCSR and can
// fail; a point at infinity or a NaN bound is refused when used, a NaN result at once; from valid
// operands no operation gives a NaN bound, and every result contains the exact value (MPFR, exact
// or directed at 2200 bits: never a closeness test).
#include <mpfr.h>

#include <catch2/catch.hpp>
#include <cfenv>
#include <cfloat>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#if defined(__x86_64__) && defined(__SSE2__)
#include <xmmintrin.h>
#endif

#include "skateproof/scalar/interval.hpp"

namespace {

using skateproof::Interval;
constexpr double kInf = std::numeric_limits<double>::infinity();

// 2200 bits hold any sum, difference or product of two doubles exactly (exponents span
// 2^-1074 .. 2^1024), so those references are exact; quotients and functions are rounded
// down and up, which decides containment of a double bound exactly.
constexpr mpfr_prec_t kPrec = 2200;

struct Mp {
  mpfr_t a, b, lo, hi;
  Mp() { mpfr_inits2(kPrec, a, b, lo, hi, static_cast<mpfr_ptr>(nullptr)); }
  ~Mp() { mpfr_clears(a, b, lo, hi, static_cast<mpfr_ptr>(nullptr)); }
  Mp(const Mp&) = delete;
  Mp& operator=(const Mp&) = delete;
};

// [lo, hi] (the directed references of one exact value) inside y.
bool encloses(const Interval& y, const Mp& m) {
  return mpfr_cmp_d(m.lo, y.lower()) >= 0 && mpfr_cmp_d(m.hi, y.upper()) <= 0;
}

// Interval ends that exercise overflow, underflow, signed zeros and infinities.
const std::vector<double>& ends() {
  static const std::vector<double> e{-kInf, -DBL_MAX,     -1.5, -1.0, -DBL_TRUE_MIN, -0.0,
                                     0.0,   DBL_TRUE_MIN, 1.0,  1.5,  DBL_MAX,       kInf};
  return e;
}

// Every set of reals with ends above: lower < +inf, upper > -inf, lower <= upper.
std::vector<Interval> special_intervals() {
  std::vector<Interval> v;
  for (double l : ends())
    for (double u : ends())
      if (l <= u && l < kInf && u > -kInf) v.emplace_back(l, u);
  return v;
}

// The finite reals of x to sample: its finite ends, ±DBL_MAX for infinite ones.
std::vector<double> samples(const Interval& x) {
  std::vector<double> s;
  s.push_back(std::isfinite(x.lower()) ? x.lower() : -DBL_MAX);
  s.push_back(std::isfinite(x.upper()) ? x.upper() : DBL_MAX);
  return s;
}

bool no_nan(const Interval& y) {
  return !std::isnan(y.lower()) && !std::isnan(y.upper()) && y.lower() <= y.upper();
}

}  // namespace

#if defined(__x86_64__) && defined(__SSE2__)
TEST_CASE("the rounding-mode checks read MXCSR, so they can fail", "[interval]") {
  REQUIRE(skateproof::current_rounding_mode() == FE_TONEAREST);
  REQUIRE(skateproof::rounding_self_test());
  const unsigned int saved = _mm_getcsr();
  // Round-down set in MXCSR only, as ldmxcsr does: glibc's fegetround() (x87) cannot see it.
  _mm_setcsr((saved & ~0x6000u) | 0x2000u);
  const int seen = skateproof::current_rounding_mode();
  const bool self_test = skateproof::rounding_self_test();
  const unsigned int after = _mm_getcsr();
  _mm_setcsr(saved);
  CHECK(seen == FE_DOWNWARD);
  CHECK_FALSE(self_test);               // the caller's mode is not to nearest: reported
  CHECK((after & 0x6000u) == 0x2000u);  // and the self-test restored it
  _mm_setcsr((saved & ~0x6000u) | 0x6000u);
  const int seen_zero = skateproof::current_rounding_mode();
  _mm_setcsr(saved);
  CHECK(seen_zero == FE_TOWARDZERO);
  CHECK(skateproof::current_rounding_mode() == FE_TONEAREST);
}
#endif

TEST_CASE("a point at infinity, a NaN bound or an infinite operand throws when used",
          "[interval]") {
  const Interval unit(0.0, 1.0);
  const Interval pinf(kInf, kInf), minf(-kInf, -kInf);
  CHECK_THROWS_AS(unit * pinf, std::invalid_argument);
  CHECK_THROWS_AS(unit * kInf, std::invalid_argument);  // 0·inf: a NaN bound, refused at once
  CHECK_THROWS_AS(kInf * unit, std::invalid_argument);
  CHECK_THROWS_AS(Interval(-1.0, kInf) + (-kInf), std::invalid_argument);  // inf − inf
  CHECK_THROWS_AS(sqr(unit + kInf), std::invalid_argument);  // [inf, inf]: refused when used
  CHECK_THROWS_AS((unit - (-kInf)) * unit, std::invalid_argument);
  CHECK_THROWS_AS(minf + pinf, std::invalid_argument);
  CHECK_THROWS_AS(Interval(kInf) + Interval(1.0), std::invalid_argument);
  CHECK_THROWS_AS(sqr(pinf), std::invalid_argument);
  CHECK_THROWS_AS(sqrt(pinf), std::invalid_argument);
  CHECK_THROWS_AS(cerlt(pinf, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(Interval(std::numeric_limits<double>::quiet_NaN(), 1.0), std::invalid_argument);
  // Half-infinite and entire intervals are sets of reals: accepted, and results stay sound.
  const Interval up(1.0, kInf);
  CHECK((up * unit).upper() == kInf);
  CHECK((up * unit).lower() == 0.0);
  const Interval q = Interval(1.0) / Interval(-1.0, 1.0);
  CHECK(q.lower() == -kInf);
  CHECK(q.upper() == kInf);
}

TEST_CASE("no NaN bound from valid operands; results contain the exact values (MPFR)",
          "[interval]") {
  const std::vector<Interval> xs = special_intervals();
  REQUIRE(xs.size() > 60);
  Mp m;
  long checked = 0, misses = 0, nans = 0;
  for (const Interval& x : xs) {
    for (const Interval& y : xs) {
      for (int op = 0; op < 4; ++op) {
        if (op == 3 && y.lower() == 0.0 && y.upper() == 0.0) {
          CHECK_THROWS(x / y);  // division by [0, 0] is empty: it throws
          continue;
        }
        const Interval r = op == 0 ? x + y : op == 1 ? x - y : op == 2 ? x * y : x / y;
        if (!no_nan(r)) {
          ++nans;
          FAIL_CHECK("op " << op << " on " << x << ", " << y << " gave " << r);
          continue;
        }
        for (double a : samples(x))
          for (double b : samples(y)) {
            if (op == 3 && b == 0.0) continue;  // not a real quotient
            mpfr_set_d(m.a, a, MPFR_RNDN);
            mpfr_set_d(m.b, b, MPFR_RNDN);
            if (op == 0) {
              mpfr_add(m.lo, m.a, m.b, MPFR_RNDN);  // exact
              mpfr_set(m.hi, m.lo, MPFR_RNDN);
            } else if (op == 1) {
              mpfr_sub(m.lo, m.a, m.b, MPFR_RNDN);
              mpfr_set(m.hi, m.lo, MPFR_RNDN);
            } else if (op == 2) {
              mpfr_mul(m.lo, m.a, m.b, MPFR_RNDN);
              mpfr_set(m.hi, m.lo, MPFR_RNDN);
            } else {
              mpfr_div(m.lo, m.a, m.b, MPFR_RNDD);
              mpfr_div(m.hi, m.a, m.b, MPFR_RNDU);
            }
            ++checked;
            if (!encloses(r, m)) {
              ++misses;
              FAIL_CHECK("op " << op << " on " << x << ", " << y << " = " << r << " misses " << a
                               << " op " << b);
            }
          }
      }
    }
    // Functions: no NaN bound, and f at each sample point inside f(x).
    const Interval fs[] = {sqr(x), sin(x), cos(x), atan(x), tanh(x)};
    for (int f = 0; f < 5; ++f) {
      const Interval& r = fs[f];
      if (!no_nan(r)) {
        ++nans;
        FAIL_CHECK("function " << f << " on " << x << " gave " << r);
        continue;
      }
      for (double a : samples(x)) {
        mpfr_set_d(m.a, a, MPFR_RNDN);
        for (int dir = 0; dir < 2; ++dir) {
          const mpfr_rnd_t rnd = dir == 0 ? MPFR_RNDD : MPFR_RNDU;
          mpfr_ptr out = dir == 0 ? m.lo : m.hi;
          switch (f) {
            case 0:
              mpfr_sqr(out, m.a, rnd);
              break;
            case 1:
              mpfr_sin(out, m.a, rnd);
              break;
            case 2:
              mpfr_cos(out, m.a, rnd);
              break;
            case 3:
              mpfr_atan(out, m.a, rnd);
              break;
            default:
              mpfr_tanh(out, m.a, rnd);
          }
        }
        ++checked;
        if (!encloses(r, m)) {
          ++misses;
          FAIL_CHECK("function " << f << " on " << x << " = " << r << " misses the value at " << a);
        }
      }
    }
    if (x.upper() >= 0.0) {  // sqrt and x^(3/2) of the part in [0, +inf)
      const Interval rs = sqrt(x), rp = pow_three_halves(x);
      CHECK(no_nan(rs));
      CHECK(no_nan(rp));
      for (double a : samples(x)) {
        if (a < 0.0) continue;
        mpfr_set_d(m.a, a, MPFR_RNDN);
        mpfr_sqrt(m.lo, m.a, MPFR_RNDD);
        mpfr_sqrt(m.hi, m.a, MPFR_RNDU);
        ++checked;
        if (!encloses(rs, m)) {
          ++misses;
          FAIL_CHECK("sqrt on " << x << " misses " << a);
        }
        mpfr_mul(m.lo, m.lo, m.a, MPFR_RNDD);  // a >= 0: a·RNDD(√a) <= a^(3/2)
        mpfr_mul(m.hi, m.hi, m.a, MPFR_RNDU);
        ++checked;
        if (!encloses(rp, m)) {
          ++misses;
          FAIL_CHECK("x^(3/2) on " << x << " misses " << a);
        }
      }
    }
  }
  CHECK(nans == 0);
  CHECK(misses == 0);
  CHECK(checked > 20000);
}

TEST_CASE("the loose division: entire where [-inf, 0] would be tight, but sound", "[interval]") {
  // Boost returns the whole line when dividend and divisor both touch 0 (interval.hpp says
  // where the certifier divides: never by an interval that can contain 0).
  const Interval q = Interval(-30.0, 0.0) / Interval(0.0, 3.0);
  CHECK(q.lower() == -kInf);
  CHECK(q.upper() == kInf);  // tight would be 0: loose, still an enclosure
  const Interval t = Interval(-30.0, -1.0) / Interval(0.0, 3.0);
  CHECK(t.upper() <= -1.0 / 3.0);  // a dividend away from 0 gives the tight half-line
  CHECK(t.lower() == -kInf);
}
