// Proven elementary functions on skateproof::Interval.
//
// Two ways to enclose f(x) at a double x, both proofs:
//  * MPFR at 53 bits: mpfr_sin/cos/atan/tanh are correctly rounded in every rounding
//    mode, so RNDD/RNDU give the two neighbouring doubles of f(x). About 1–2 µs.
//  * Fast path: argument reduction and a Taylor polynomial evaluated in interval
//    arithmetic, with the Lagrange remainder added as an interval; every constant
//    (π/2 in three parts, 1/n!, 1/(2i+1), atan(j/8)) is an MPFR enclosure. Some 60 ns.
// Interval functions combine endpoint enclosures with monotonicity: sin and cos are
// monotone on each quadrant [kπ/2, (k+1)π/2], and ±1 is added for every quadrant
// boundary inside the interval where an extremum lies.
#include "skateproof/scalar/interval.hpp"

#include <mpfr.h>

#include <array>
#include <cfenv>
#include <cmath>
#include <ios>
#include <stdexcept>

namespace skateproof {
namespace {

// Interval arithmetic without per-operation mode switches: valid only inside the scope
// of an IntervalRounding object, which sets the mode upward for rounded_arith_opp.
using Fast = bni::unprotect<Interval>::type;

constexpr double kFastLimit = 0x1p20;   // |x| for the fast sin/cos reduction
constexpr int kTrigTerms = 10;          // Taylor terms of sin, cos for |r| <= π/4
constexpr int kAtanTerms = 8;           // Taylor terms of atan for |u| <= 1/16
constexpr mpfr_prec_t kBigPrec = 1200;  // > 1024 + 64: exact quadrant of any double

struct Bounds {
  double lo, hi;
};

// Thread-local MPFR scratch variables: no allocation per call, safe under oneTBB.
struct MpfrScratch {
  mpfr_t x, y;                                         // 53-bit point evaluation
  mpfr_t big_lo, big_hi, big_t, qa, qb, hp_lo, hp_hi;  // quadrants of huge arguments
  MpfrScratch() {
    mpfr_inits2(53, x, y, static_cast<mpfr_ptr>(nullptr));
    mpfr_inits2(kBigPrec, big_lo, big_hi, big_t, qa, qb, hp_lo, hp_hi,
                static_cast<mpfr_ptr>(nullptr));
    mpfr_const_pi(hp_lo, MPFR_RNDD);
    mpfr_const_pi(hp_hi, MPFR_RNDU);
    mpfr_div_2ui(hp_lo, hp_lo, 1, MPFR_RNDD);  // exact
    mpfr_div_2ui(hp_hi, hp_hi, 1, MPFR_RNDU);
  }
  ~MpfrScratch() {
    mpfr_clears(x, y, big_lo, big_hi, big_t, qa, qb, hp_lo, hp_hi, static_cast<mpfr_ptr>(nullptr));
    mpfr_free_cache();
  }
  MpfrScratch(const MpfrScratch&) = delete;
  MpfrScratch& operator=(const MpfrScratch&) = delete;
};

MpfrScratch& scratch() {
  thread_local MpfrScratch s;
  return s;
}

// Enclosure of v = a / b for exact MPFR integers a, b.
Bounds ratio_bounds(unsigned long a, const mpfr_t b, mpfr_t tmp) {
  Bounds r;
  mpfr_ui_div(tmp, a, b, MPFR_RNDD);
  r.lo = mpfr_get_d(tmp, MPFR_RNDD);
  mpfr_ui_div(tmp, a, b, MPFR_RNDU);
  r.hi = mpfr_get_d(tmp, MPFR_RNDU);
  return r;
}

struct Tables {
  Bounds pi;
  double c1, c2;  // π/2 ≈ c1 + c2 + c3, c1 and c2 with 31 significant bits
  Bounds c3;
  double two_over_pi;                     // only steers the choice of k: any value would be sound
  std::array<Bounds, kTrigTerms> sin_c;   // (-1)^i / (2i+1)!
  std::array<Bounds, kTrigTerms> cos_c;   // (-1)^i / (2i)!
  double sin_rem, cos_rem;                // 1/(2N+1)!, 1/(2N)!, rounded up
  std::array<Bounds, kAtanTerms> atan_c;  // (-1)^i / (2i+1)
  double atan_rem;                        // 1/(2N+1), rounded up
  std::array<Bounds, 9> atan_j;           // atan(j/8)

  Tables() {
    mpfr_t p, t, f;
    mpfr_inits2(256, p, t, f, static_cast<mpfr_ptr>(nullptr));
    mpfr_const_pi(t, MPFR_RNDD);
    pi.lo = mpfr_get_d(t, MPFR_RNDD);
    mpfr_const_pi(t, MPFR_RNDU);
    pi.hi = mpfr_get_d(t, MPFR_RNDU);
    // c1 = RN_31(π/2), c2 = RN_31(π/2 - c1): 31-bit doubles, so k·c1 and k·c2 are
    // exact for |k| <= 2^20. c3 encloses π/2 - c1 - c2, from directed π at 256 bits.
    mpfr_const_pi(p, MPFR_RNDN);
    mpfr_div_2ui(p, p, 1, MPFR_RNDN);
    mpfr_set_prec(t, 31);
    mpfr_set(t, p, MPFR_RNDN);
    c1 = mpfr_get_d(t, MPFR_RNDN);  // exact
    mpfr_sub_d(f, p, c1, MPFR_RNDN);
    mpfr_set(t, f, MPFR_RNDN);
    c2 = mpfr_get_d(t, MPFR_RNDN);  // exact
    mpfr_set_prec(t, 256);
    mpfr_const_pi(f, MPFR_RNDD);
    mpfr_div_2ui(f, f, 1, MPFR_RNDD);  // exact
    mpfr_sub_d(f, f, c1, MPFR_RNDD);   // exact at 256 bits
    mpfr_sub_d(f, f, c2, MPFR_RNDD);
    c3.lo = mpfr_get_d(f, MPFR_RNDD);
    mpfr_const_pi(f, MPFR_RNDU);
    mpfr_div_2ui(f, f, 1, MPFR_RNDU);
    mpfr_sub_d(f, f, c1, MPFR_RNDU);
    mpfr_sub_d(f, f, c2, MPFR_RNDU);
    c3.hi = mpfr_get_d(f, MPFR_RNDU);
    mpfr_set_ui(t, 2, MPFR_RNDN);
    mpfr_const_pi(f, MPFR_RNDN);
    mpfr_div(t, t, f, MPFR_RNDN);
    two_over_pi = mpfr_get_d(t, MPFR_RNDN);

    for (int i = 0; i < kTrigTerms; ++i) {
      mpfr_fac_ui(f, 2 * i + 1, MPFR_RNDN);  // exact: (2N+1)! < 2^256
      Bounds b = ratio_bounds(1, f, t);
      sin_c[i] = (i % 2 == 0) ? b : Bounds{-b.hi, -b.lo};
      mpfr_fac_ui(f, 2 * i, MPFR_RNDN);
      b = ratio_bounds(1, f, t);
      cos_c[i] = (i % 2 == 0) ? b : Bounds{-b.hi, -b.lo};
    }
    mpfr_fac_ui(f, 2 * kTrigTerms + 1, MPFR_RNDN);
    sin_rem = ratio_bounds(1, f, t).hi;
    mpfr_fac_ui(f, 2 * kTrigTerms, MPFR_RNDN);
    cos_rem = ratio_bounds(1, f, t).hi;
    for (int i = 0; i < kAtanTerms; ++i) {
      mpfr_set_ui(f, 2 * i + 1, MPFR_RNDN);
      const Bounds b = ratio_bounds(1, f, t);
      atan_c[i] = (i % 2 == 0) ? b : Bounds{-b.hi, -b.lo};
    }
    mpfr_set_ui(f, 2 * kAtanTerms + 1, MPFR_RNDN);
    atan_rem = ratio_bounds(1, f, t).hi;
    for (int j = 0; j <= 8; ++j) {
      mpfr_set_ui(f, j, MPFR_RNDN);
      mpfr_div_2ui(f, f, 3, MPFR_RNDN);  // exact j/8
      mpfr_atan(t, f, MPFR_RNDD);
      atan_j[j].lo = mpfr_get_d(t, MPFR_RNDD);
      mpfr_atan(t, f, MPFR_RNDU);
      atan_j[j].hi = mpfr_get_d(t, MPFR_RNDU);
    }
    mpfr_clears(p, t, f, static_cast<mpfr_ptr>(nullptr));
  }
};

const Tables& tables() {
  static const Tables t;
  return t;
}

Fast fast(const Bounds& b) { return Fast(b.lo, b.hi); }

// Σ c_i s^i + s^N·[-rem, rem] for s >= 0 (Horner form), with the directed roundings
// written out: inside an IntervalRounding scope the mode is upward, and
// down(a·b) = -((-a)·b), down(a+b) = -((-a)-b). Sign cases are those of s >= 0, so
// no general interval product is needed (this is the hot loop of sin/cos/atan).
// The inputs come from, and the result goes to, Boost operations that pass through
// volatile memory, which pins this code between the mode switches.
template <std::size_t N>
Fast horner(const Fast& s, const std::array<Bounds, N>& c, double rem) {
  const double sl = s.lower();
  const double sh = s.upper();
  double pl = -rem;
  double ph = rem;
  for (std::size_t i = N; i-- > 0;) {
    const double ql = pl >= 0.0 ? -((-sl) * pl) : -((-sh) * pl);
    const double qh = ph >= 0.0 ? sh * ph : sl * ph;
    pl = -((-c[i].lo) - ql);
    ph = c[i].hi + qh;
  }
  return Fast(pl, ph);
}

// Fast enclosure of sin (phase 0) or cos (phase 1) at x, and the quadrant index
// q = floor(x / (π/2)). Returns false when |x| > kFastLimit or when x is so close to a
// multiple of π/2 that the reduced argument is not known to 4 ulps (relative 2^-50),
// which keeps point enclosures a few ulps wide; the MPFR path then takes over.
bool trig_point_fast(double x, int phase, Interval* value, long* quadrant) {
  if (!(std::fabs(x) <= kFastLimit)) return false;
  const Tables& t = tables();
  // Any integer k is sound (r is enclosed below); std::round, unlike nearbyint, does not
  // depend on the rounding mode, which is upward inside an IntervalRounding scope.
  const double kd = std::round(x * t.two_over_pi);
  const long k = static_cast<long>(kd);
  IntervalRounding rnd;
  const Fast kk(kd);
  // r = x - k·π/2; k·c1 and k·c2 are exact (|k| <= 2^20, 31-bit c1, c2).
  const Fast r = ((Fast(x) - kk * Fast(t.c1)) - kk * Fast(t.c2)) - kk * fast(t.c3);
  if (!(r.lower() > -1.0 && r.upper() < 1.0)) return false;
  long q;
  if (r.lower() >= 0.0) {
    q = k;
  } else if (r.upper() < 0.0) {
    q = k - 1;
  } else {
    return false;
  }
  const double mag = r.lower() >= 0.0 ? r.lower() : -r.upper();  // r does not contain 0
  if (r.upper() - r.lower() > 0x1p-50 * mag) return false;
  const Fast s = square(r);
  const int m = static_cast<int>(((k % 4) + 4 + phase) % 4);  // cos x = sin(x + π/2)
  Fast v;
  switch (m) {
    case 0:
      v = r * horner(s, t.sin_c, t.sin_rem);
      break;
    case 1:
      v = horner(s, t.cos_c, t.cos_rem);
      break;
    case 2:
      v = -(r * horner(s, t.sin_c, t.sin_rem));
      break;
    default:
      v = -horner(s, t.cos_c, t.cos_rem);
      break;
  }
  *value = Interval(v.lower() < -1.0 ? -1.0 : v.lower(), v.upper() > 1.0 ? 1.0 : v.upper());
  *quadrant = q;
  return true;
}

using MpfrFn = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t);

// Correctly rounded enclosure [RNDD f(x), RNDU f(x)] from one MPFR call.
Interval mpfr_point(MpfrFn fn, double x) {
  MpfrScratch& s = scratch();
  mpfr_set_d(s.x, x, MPFR_RNDN);  // exact
  const int inexact = fn(s.y, s.x, MPFR_RNDD);
  const double lo = mpfr_get_d(s.y, MPFR_RNDD);
  if (inexact != 0) mpfr_nextabove(s.y);
  return Interval(lo, mpfr_get_d(s.y, MPFR_RNDU));
}

// q = floor(x / (π/2)) exactly, at kBigPrec bits; false if not decided (never seen).
bool quadrant_mpfr(double x, mpfr_t q) {
  MpfrScratch& s = scratch();
  mpfr_set_d(s.big_t, x, MPFR_RNDN);
  // x / [hp_lo, hp_hi] lies between the four directed quotients.
  mpfr_div(s.big_lo, s.big_t, s.hp_lo, MPFR_RNDD);
  mpfr_div(q, s.big_t, s.hp_hi, MPFR_RNDD);
  mpfr_min(s.big_lo, s.big_lo, q, MPFR_RNDN);
  mpfr_div(s.big_hi, s.big_t, s.hp_lo, MPFR_RNDU);
  mpfr_div(q, s.big_t, s.hp_hi, MPFR_RNDU);
  mpfr_max(s.big_hi, s.big_hi, q, MPFR_RNDN);
  mpfr_floor(s.big_lo, s.big_lo);
  mpfr_floor(s.big_hi, s.big_hi);
  if (!mpfr_equal_p(s.big_lo, s.big_hi)) return false;
  mpfr_set(q, s.big_lo, MPFR_RNDN);
  return true;
}

// sin (phase 0) or cos (phase 1) over [a, b].
Interval trig(const Interval& x, int phase) {
  const double a = x.lower();
  const double b = x.upper();
  const Interval whole(-1.0, 1.0);
  Interval va, vb;
  long qa = 0;
  long qb = 0;
  const bool fa = trig_point_fast(a, phase, &va, &qa);
  if (a == b) {
    if (fa) return va;
    const Interval v =
        phase == 0 ? interval_detail::sin_point_mpfr(a) : interval_detail::cos_point_mpfr(a);
    return Interval(std::fmax(v.lower(), -1.0), std::fmin(v.upper(), 1.0));
  }
  if (!(b - a < 6.28)) return whole;  // also infinite ends; 6.28 < 2π
  const bool fb = trig_point_fast(b, phase, &vb, &qb);
  long m;  // qa mod 4
  long d;  // qb - qa
  if (fa && fb) {
    m = ((qa % 4) + 4) % 4;
    d = qb - qa;
  } else {
    MpfrScratch& s = scratch();
    if (!quadrant_mpfr(a, s.qa) || !quadrant_mpfr(b, s.qb)) return whole;
    mpfr_sub(s.qb, s.qb, s.qa, MPFR_RNDN);  // exact at kBigPrec bits
    if (mpfr_cmp_ui(s.qb, 4) >= 0) return whole;
    d = mpfr_get_si(s.qb, MPFR_RNDN);
    mpfr_fmod_ui(s.qa, s.qa, 4, MPFR_RNDN);  // exact, sign of qa
    m = (mpfr_get_si(s.qa, MPFR_RNDN) + 4) % 4;
  }
  if (d >= 4) return whole;
  if (!fa)
    va = phase == 0 ? interval_detail::sin_point_mpfr(a) : interval_detail::cos_point_mpfr(a);
  if (!fb)
    vb = phase == 0 ? interval_detail::sin_point_mpfr(b) : interval_detail::cos_point_mpfr(b);
  double lo = std::fmin(va.lower(), vb.lower());
  double hi = std::fmax(va.upper(), vb.upper());
  // Boundaries kπ/2 with qa < k <= qb lie in (a, b]; sin peaks at k ≡ 1, bottoms at
  // k ≡ 3 (mod 4); cos = sin shifted by one quadrant.
  for (long j = 1; j <= d; ++j) {
    const long kmod = (m + j + phase) % 4;
    if (kmod == 1) hi = 1.0;
    if (kmod == 3) lo = -1.0;
  }
  return Interval(std::fmax(lo, -1.0), std::fmin(hi, 1.0));
}

}  // namespace

namespace interval_detail {

bool sin_point_fast(double x, Interval* out) {
  long q;
  return trig_point_fast(x, 0, out, &q);
}

bool cos_point_fast(double x, Interval* out) {
  long q;
  return trig_point_fast(x, 1, out, &q);
}

bool atan_point_fast(double x, Interval* out) {
  if (std::isnan(x)) return false;
  const Tables& t = tables();
  if (std::isinf(x)) {  // the infinite end of [a, +inf] or [-inf, b]: atan's limit ±π/2
    *out =
        x > 0 ? Interval(0.5 * t.pi.lo, 0.5 * t.pi.hi) : Interval(-0.5 * t.pi.hi, -0.5 * t.pi.lo);
    return true;
  }
  const bool neg = std::signbit(x);
  const double ax = std::fabs(x);
  const bool big = ax > 1.0;
  IntervalRounding rnd;
  // atan x = π/2 - atan(1/x) for x > 1; then atan(tt) = atan(c) + atan(u) with
  // c = j/8 near tt and u = (tt - c)/(1 + tt·c), |u| <= 1/16.
  const Fast tt = big ? Fast(1.0) / Fast(ax) : Fast(ax);
  const int j = static_cast<int>(std::fmin(8.0, std::floor(tt.lower() * 8.0 + 0.5)));
  const double c = j * 0.125;  // exact
  const Fast u = j == 0 ? tt : (tt - Fast(c)) / (Fast(1.0) + tt * Fast(c));
  Fast v = fast(t.atan_j[j]) + u * horner(square(u), t.atan_c, t.atan_rem);
  if (big) v = Fast(t.pi.lo * 0.5, t.pi.hi * 0.5) - v;
  if (neg) v = -v;
  *out = Interval(v.lower(), v.upper());
  return true;
}

Interval sin_point_mpfr(double x) { return mpfr_point(&mpfr_sin, x); }
Interval cos_point_mpfr(double x) { return mpfr_point(&mpfr_cos, x); }
Interval atan_point_mpfr(double x) { return mpfr_point(&mpfr_atan, x); }

Interval sin_point(double x) { return trig(Interval(x), 0); }
Interval cos_point(double x) { return trig(Interval(x), 1); }

Interval atan_point(double x) {
  Interval v;
  if (atan_point_fast(x, &v)) return v;
  return atan_point_mpfr(x);
}

}  // namespace interval_detail

Interval interval_pi() {
  const Bounds& p = tables().pi;
  return Interval(p.lo, p.hi);
}

Interval interval_two_pi() {
  const Bounds& p = tables().pi;
  return Interval(2.0 * p.lo, 2.0 * p.hi);  // exact
}

Interval interval_half_pi() {
  const Bounds& p = tables().pi;
  return Interval(0.5 * p.lo, 0.5 * p.hi);  // exact
}

Interval interval_ratio(long p, long q) {
  if (q == 0) throw std::invalid_argument("interval_ratio: zero denominator");
  mpfr_t n, r;
  mpfr_init2(n, 64);
  mpfr_init2(r, 53);
  mpfr_set_si(n, p, MPFR_RNDN);  // exact
  mpfr_div_si(r, n, q, MPFR_RNDD);
  const double lo = mpfr_get_d(r, MPFR_RNDD);
  mpfr_div_si(r, n, q, MPFR_RNDU);
  const double hi = mpfr_get_d(r, MPFR_RNDU);
  mpfr_clears(n, r, static_cast<mpfr_ptr>(nullptr));
  return Interval(lo, hi);
}

Interval sin(const Interval& x) { return trig(x, 0); }
Interval cos(const Interval& x) { return trig(x, 1); }

Interval atan(const Interval& x) {
  const double a = x.lower();
  const double b = x.upper();
  const Interval va = interval_detail::atan_point(a);
  if (a == b) return va;
  return Interval(va.lower(), interval_detail::atan_point(b).upper());
}

Interval tanh(const Interval& x) {
  const double lo = mpfr_point(&mpfr_tanh, x.lower()).lower();
  return Interval(lo, mpfr_point(&mpfr_tanh, x.upper()).upper());
}

Interval sqrt(const Interval& x) { return boost::numeric::sqrt(x); }

Interval sqr(const Interval& x) { return boost::numeric::square(x); }

Interval pow_three_halves(const Interval& x) {
  if (x.upper() < 0.0) return boost::numeric::sqrt(x);  // empty: throws
  const Interval y(std::fmax(x.lower(), 0.0), x.upper());
  return y * boost::numeric::sqrt(y);
}

std::ostream& operator<<(std::ostream& os, const Interval& x) {
  const std::streamsize old = os.precision(17);
  os << '[' << x.lower() << ", " << x.upper() << ']';
  os.precision(old);
  return os;
}

namespace {

// lo < v < hi strictly for an MPFR value v (comparisons are exact).
bool brackets_strictly(const Interval& i, const mpfr_t v) {
  return i.lower() < i.upper() && mpfr_cmp_d(v, i.lower()) > 0 && mpfr_cmp_d(v, i.upper()) < 0;
}

}  // namespace

namespace interval_detail {
void throw_nan_bound() {
  throw std::invalid_argument("interval: an operation gave a NaN bound (an infinite operand)");
}
void throw_point_at_infinity() {
  throw std::invalid_argument("interval: an infinite point or a NaN bound is no set of reals");
}
}  // namespace interval_detail

int current_rounding_mode() {
#if defined(__x86_64__) && defined(__SSE2__)
  unsigned int m = 0;
  SseRoundingControl::get_rounding_mode(m);
  switch (m & IntervalRounding::kMask) {
    case 0x0000u:
      return FE_TONEAREST;
    case 0x2000u:
      return FE_DOWNWARD;
    case 0x4000u:
      return FE_UPWARD;
    default:
      return FE_TOWARDZERO;
  }
#else
  return std::fegetround();
#endif
}

bool rounding_self_test() {
  // volatile operands: the compiler cannot fold these operations at compile time.
  volatile double v_one = 1.0;
  volatile double v_two = 2.0;
  volatile double v_three = 3.0;
  volatile double v_tiny = 0x1p-60;
  const double one = v_one;
  const double two = v_two;
  const double three = v_three;
  const double tiny = v_tiny;
  const int mode_before = current_rounding_mode();
#if defined(__x86_64__) && defined(__SSE2__)
  const bool in_scope = interval_detail::upward_scope_depth > 0;
#else
  const bool in_scope = false;
#endif
  bool ok = mode_before == (in_scope ? FE_UPWARD : FE_TONEAREST);
  mpfr_t e;
  mpfr_init2(e, 256);

  const Interval third = Interval(one) / Interval(three);
  mpfr_set_ui(e, 1, MPFR_RNDN);
  mpfr_div_ui(e, e, 3, MPFR_RNDN);  // 1/3 to 2^-256: strictness below is decided
  ok = ok && brackets_strictly(third, e);
  // Exactly: 3·lo < 1 < 3·hi (products of a double by 3 are exact at 256 bits).
  mpfr_set_d(e, third.lower(), MPFR_RNDN);
  mpfr_mul_ui(e, e, 3, MPFR_RNDN);
  ok = ok && mpfr_cmp_ui(e, 1) < 0;
  mpfr_set_d(e, third.upper(), MPFR_RNDN);
  mpfr_mul_ui(e, e, 3, MPFR_RNDN);
  ok = ok && mpfr_cmp_ui(e, 1) > 0;

  const Interval r2 = sqrt(Interval(two));
  mpfr_set_d(e, r2.lower(), MPFR_RNDN);
  mpfr_sqr(e, e, MPFR_RNDN);  // exact at 256 bits
  ok = ok && r2.lower() < r2.upper() && mpfr_cmp_ui(e, 2) < 0;
  mpfr_set_d(e, r2.upper(), MPFR_RNDN);
  mpfr_sqr(e, e, MPFR_RNDN);
  ok = ok && mpfr_cmp_ui(e, 2) > 0;

  const Interval sum = Interval(one) + Interval(tiny);
  const Interval diff = Interval(one) - Interval(tiny);
  const Interval prod = third * Interval(three);
  ok = ok && sum.lower() == 1.0 && sum.upper() > 1.0;
  ok = ok && diff.lower() < 1.0 && diff.upper() == 1.0;
  ok = ok && prod.lower() <= 1.0 && prod.upper() >= 1.0 && prod.lower() < prod.upper();

  mpfr_set_ui(e, 1, MPFR_RNDN);
  mpfr_sin(e, e, MPFR_RNDN);
  ok = ok && brackets_strictly(sin(Interval(one)), e);
  mpfr_set_ui(e, 1, MPFR_RNDN);
  mpfr_cos(e, e, MPFR_RNDN);
  ok = ok && brackets_strictly(cos(Interval(one)), e);
  mpfr_set_ui(e, 2, MPFR_RNDN);
  mpfr_atan(e, e, MPFR_RNDN);
  ok = ok && brackets_strictly(atan(Interval(two)), e);
  mpfr_const_pi(e, MPFR_RNDN);
  ok = ok && brackets_strictly(interval_pi(), e);

  mpfr_clear(e);
  ok = ok && current_rounding_mode() == mode_before;
  return ok;
}

}  // namespace skateproof
