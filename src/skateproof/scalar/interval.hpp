// Rigorous interval scalar for the certifier: Boost.Numeric.Interval<double> with
// directed rounding and proven elementary functions.
#pragma once

// Only the Boost sub-headers we need: boost/numeric/interval.hpp would pull in
// transc.hpp, whose sin/cos/atan rely on glibc honouring the rounding mode, which it
// does not (its enclosures miss the true value).
#include <boost/numeric/interval/interval.hpp>
#include <boost/numeric/interval/rounding.hpp>
#include <boost/numeric/interval/rounded_arith.hpp>
#include <boost/numeric/interval/hw_rounding.hpp>
#include <boost/numeric/interval/checking.hpp>
#include <boost/numeric/interval/policies.hpp>
#include <boost/numeric/interval/arith.hpp>
#include <boost/numeric/interval/arith2.hpp>
#include <boost/numeric/interval/utility.hpp>
#include <boost/numeric/interval/compare/explicit.hpp>

#include <algorithm>
#include <cfenv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <type_traits>

namespace skateproof {

namespace bni = boost::numeric::interval_lib;

#if defined(__x86_64__) && defined(__SSE2__)
/// Rounding control for SSE doubles: reads and writes MXCSR only. glibc's fesetround
/// also reloads the x87 control word and costs about 25 ns here, which doubled the cost
/// of every interval operation (bench_interval). Doubles never use the x87 unit on
/// x86-64. Ordering: the asm statements are volatile with a memory clobber, and
/// Boost's force_rounding passes every result through a volatile, so no rounded
/// operation can move across a mode switch.
struct SseRoundingControl {
  using rounding_mode = unsigned int;
  static void set_rounding_mode(rounding_mode mode) {
    __asm__ __volatile__("ldmxcsr %0" : : "m"(mode) : "memory");
  }
  static void get_rounding_mode(rounding_mode& mode) {
    __asm__ __volatile__("stmxcsr %0" : "=m"(mode) : : "memory");
  }
  static void downward() { set_rounding_bits(0x2000u); }
  static void upward() { set_rounding_bits(0x4000u); }
  static void to_nearest() { set_rounding_bits(0x0000u); }
  static void toward_zero() { set_rounding_bits(0x6000u); }
  static double to_int(const double& x) { return std::nearbyint(x); }  // current mode
  static double force_rounding(const double& r) {
    volatile double r_ = r;
    return r_;
  }

 private:
  static void set_rounding_bits(unsigned int bits) {
    rounding_mode mode;
    get_rounding_mode(mode);
    set_rounding_mode((mode & ~0x6000u) | bits);
  }
};
#else
using SseRoundingControl = bni::rounding_control<double>;
#endif

/// Rounding policy of Interval. It lives in namespace skateproof so that argument-
/// dependent lookup finds skateproof::sin etc. for Interval (the namespaces of template
/// arguments are associated namespaces). rounded_arith_opp keeps the rounding mode
/// upward and obtains downward results by negation; bench_interval measures opp against
/// rounded_arith_std: opp is faster (one mode switch instead of two); both are sound.
namespace interval_detail {
[[noreturn]] void throw_nan_bound();
/// Out of line, so that the check every operand gets stays two compares (bench_interval).
[[noreturn]] void throw_point_at_infinity();
inline double checked(double r) {
  if (r != r) [[unlikely]]
    throw_nan_bound();
  return r;
}
/// The rounded operations Boost's interval arithmetic calls, each result checked: a NaN
/// bound (0·inf, inf − inf, inf/inf: only from an infinite double operand, since valid
/// interval operands never form these, IntervalChecking) throws instead of being returned.
template <class Base>
struct NanChecked : Base {
  double add_down(const double& x, const double& y) { return checked(Base::add_down(x, y)); }
  double add_up(const double& x, const double& y) { return checked(Base::add_up(x, y)); }
  double sub_down(const double& x, const double& y) { return checked(Base::sub_down(x, y)); }
  double sub_up(const double& x, const double& y) { return checked(Base::sub_up(x, y)); }
  double mul_down(const double& x, const double& y) { return checked(Base::mul_down(x, y)); }
  double mul_up(const double& x, const double& y) { return checked(Base::mul_up(x, y)); }
  double div_down(const double& x, const double& y) { return checked(Base::div_down(x, y)); }
  double div_up(const double& x, const double& y) { return checked(Base::div_up(x, y)); }
};
}  // namespace interval_detail

#if defined(__x86_64__) && defined(__SSE2__)
namespace interval_detail {
/// Depth of UpwardRoundingScope on this thread (MXCSR is per thread, so is this).
inline thread_local int upward_scope_depth = 0;
}  // namespace interval_detail

/// Every operation sets the mode upward and restores the caller's mode at its end, except
/// inside an UpwardRoundingScope (below), where the mode is known to be upward and
/// operations touch MXCSR not at all. Boost's save_state reads and writes MXCSR on every
/// operation, and those accesses (stmxcsr stalls too) were 40 % and then 29 % of the
/// certifier's time (perf on bench_certify).
struct IntervalRounding
    : interval_detail::NanChecked<bni::rounded_arith_opp<double, SseRoundingControl>> {
  IntervalRounding() {
    if (interval_detail::upward_scope_depth > 0) return;
    get_rounding_mode(saved_);
    set_rounding_mode((saved_ & ~kMask) | kUp);
    restore_ = true;
  }
  ~IntervalRounding() {
    if (restore_) set_rounding_mode(saved_);
  }
  IntervalRounding(const IntervalRounding&) = delete;
  IntervalRounding& operator=(const IntervalRounding&) = delete;
  using unprotected_rounding =
      bni::detail::save_state_unprotected<bni::rounded_arith_opp<double, SseRoundingControl>>;
  static constexpr unsigned int kMask = 0x6000u, kUp = 0x4000u;  // MXCSR rounding control

 private:
  unsigned int saved_ = 0;
  bool restore_ = false;
};

/// Runs a scope in upward rounding, the mode every Interval operation needs, so that they
/// need no mode switch. Sound because nothing in such a scope changes the mode for good:
/// Interval operations that switch it (rounded_arith_opp's downward or to-nearest steps)
/// switch it back to upward, and MPFR, Eigen and the formulas do not touch it. The
/// destructor checks that the mode is still upward and aborts otherwise. Doubles computed
/// in the scope are rounded upward: use it only where they are heuristics (the
/// certifier's box evaluations: centres, split choices), never results.
class UpwardRoundingScope {
 public:
  UpwardRoundingScope() {
    if (interval_detail::upward_scope_depth++ > 0) return;
    SseRoundingControl::get_rounding_mode(saved_);
    SseRoundingControl::set_rounding_mode((saved_ & ~IntervalRounding::kMask) |
                                          IntervalRounding::kUp);
  }
  ~UpwardRoundingScope() {
    if (--interval_detail::upward_scope_depth > 0) return;
    unsigned int now;
    SseRoundingControl::get_rounding_mode(now);
    if ((now & IntervalRounding::kMask) != IntervalRounding::kUp) std::abort();
    SseRoundingControl::set_rounding_mode(saved_);
  }
  UpwardRoundingScope(const UpwardRoundingScope&) = delete;
  UpwardRoundingScope& operator=(const UpwardRoundingScope&) = delete;

 private:
  unsigned int saved_ = 0;
};
#else
struct IntervalRounding : interval_detail::NanChecked<
                              bni::save_state<bni::rounded_arith_opp<double, SseRoundingControl>>> {
};
/// Elsewhere a no-op: every operation sets and restores the mode itself.
struct UpwardRoundingScope {};
#endif

/// Checking policy: creating an empty interval (sqrt of a certainly negative interval,
/// division by [0,0], lower > upper) or an interval from NaN throws instead of
/// propagating a silent NaN bound into a certificate.
///
/// Infinite bounds. [a, +inf], [-inf, b] and [-inf, +inf] are sets of reals and arise as
/// results (overflow, division by an interval containing 0); [+inf, +inf] and [-inf, -inf]
/// (Interval(INF), or a bound that is NaN) are not, and Boost would turn them into NaN
/// bounds ([0, 1] * [inf, inf] = [nan, inf]). Boost passes every operand of every
/// operation and comparison through is_empty (detail::test_input), so that is where they are
/// refused: using one throws. No NaN bound can arise otherwise: from operands with
/// lower < +inf and upper > -inf, every Boost operation and every function of interval.cpp
/// gives such a result again (a lower bound is rounded down, so a finite one never becomes
/// +inf), and Boost's sign-case products and quotients never form 0·inf, inf/inf or inf − inf
/// (tests/scalar: every operation on every pair of intervals with ends among
/// {±inf, ±DBL_MAX, ±1, ±tiny, ±0}). An infinite double operand (x * INF) gives either a
/// NaN bound, refused by IntervalRounding at once, or a point at infinity, refused when used.
struct IntervalChecking : bni::checking_no_empty<double, bni::checking_catch_nan<double>> {
  static bool is_empty(const double& l, const double& u) {
    if (!(l < std::numeric_limits<double>::infinity()) ||
        !(u > -std::numeric_limits<double>::infinity())) [[unlikely]]
      interval_detail::throw_point_at_infinity();
    return false;
  }
};

/// The certifier's scalar.
///
/// Division: x / y with 0 in y is Boost's, which returns the whole line when x touches 0 too
/// ([-30, 0] / [0, 3]; tight would be [-inf, 0]): sound, only loose. The certifier never
/// divides by an interval that can contain 0: its divisors are 1 + w² ≥ 1 and its powers
/// (det_H_g_bar_closed, Ψ (36) and ∂Ψ), ν + w̃² ≥ ν > 0 (the scaled closed form), 1 + x²
/// (autodiff's atan), constants, and a proven L > 0 (sup ‖H̄_g⁻¹‖ in certify.cpp). Elsewhere
/// a divisor containing 0 can only make a bound infinite, never wrong.
using Interval =
    boost::numeric::interval<double, bni::policies<IntervalRounding, IntervalChecking>>;

// Comparison operators between intervals are deliberately absent (deleted): Boost's
// defaults throw when the answer is undecided, and a silently "certain" operator<
// would make std::max, Eigen pivoting and the like return non-enclosures. Formula code
// states what it means with Boost's explicit comparisons: cerlt/cerle/cergt/cerge
// (certainly) and poslt/posle/posgt/posge (possibly), found by ADL.
// Constrained templates, not plain functions: Boost's interval has an unconstrained
// template constructor interval(const T1&), so a plain `operator<(const Interval&, double)`
// would be a viable candidate for ANY operands (std::fpos, std::strong_ordering, ...) and
// make unrelated comparisons in code that sees this namespace ambiguous.
template <typename A, typename B>
concept IntervalOperand = std::is_same_v<A, Interval> &&
    (std::is_same_v<B, Interval> || std::is_arithmetic_v<B>);
template <typename A, typename B>
requires(IntervalOperand<A, B> || IntervalOperand<B, A>) bool operator<(const A&,
                                                                        const B&) = delete;
template <typename A, typename B>
requires(IntervalOperand<A, B> || IntervalOperand<B, A>) bool operator<=(const A&,
                                                                         const B&) = delete;
template <typename A, typename B>
requires(IntervalOperand<A, B> || IntervalOperand<B, A>) bool operator>(const A&,
                                                                        const B&) = delete;
template <typename A, typename B>
requires(IntervalOperand<A, B> || IntervalOperand<B, A>) bool operator>=(const A&,
                                                                         const B&) = delete;
template <typename A, typename B>
requires(IntervalOperand<A, B> || IntervalOperand<B, A>) bool operator==(const A&,
                                                                         const B&) = delete;
template <typename A, typename B>
requires(IntervalOperand<A, B> || IntervalOperand<B, A>) bool operator!=(const A&,
                                                                         const B&) = delete;

// Boost's explicit comparisons do not check their operands; these exact-match overloads
// (preferred to Boost's templates) refuse a point at infinity or a NaN bound as every
// operation does (IntervalChecking), so cergt([inf, inf], 0) cannot answer "certainly".
#define SKATEPROOF_CHECKED_COMPARISON(name)                \
  inline bool name(const Interval& x, const Interval& y) { \
    IntervalChecking::is_empty(x.lower(), x.upper());      \
    IntervalChecking::is_empty(y.lower(), y.upper());      \
    return bni::name(x, y);                                \
  }                                                        \
  inline bool name(const Interval& x, double y) {          \
    IntervalChecking::is_empty(x.lower(), x.upper());      \
    return bni::name(x, y);                                \
  }                                                        \
  inline bool name(double x, const Interval& y) {          \
    IntervalChecking::is_empty(y.lower(), y.upper());      \
    return bni::name(x, y);                                \
  }
SKATEPROOF_CHECKED_COMPARISON(cerlt)
SKATEPROOF_CHECKED_COMPARISON(cerle)
SKATEPROOF_CHECKED_COMPARISON(cergt)
SKATEPROOF_CHECKED_COMPARISON(cerge)
SKATEPROOF_CHECKED_COMPARISON(poslt)
SKATEPROOF_CHECKED_COMPARISON(posle)
SKATEPROOF_CHECKED_COMPARISON(posgt)
SKATEPROOF_CHECKED_COMPARISON(posge)
#undef SKATEPROOF_CHECKED_COMPARISON

// ---- Constants: enclosures computed with MPFR from exact integers, never literals.

/// Enclosure of π, [RNDD(π), RNDU(π)] at 53 bits (one ulp wide).
Interval interval_pi();
/// Enclosure of 2π (exact doubling of interval_pi()).
Interval interval_two_pi();
/// Enclosure of π/2 (exact halving of interval_pi()).
Interval interval_half_pi();
/// Enclosure of the rational p/q, [RNDD(p/q), RNDU(p/q)]; throws
/// std::invalid_argument if q == 0.
Interval interval_ratio(long p, long q);

// ---- Elementary functions, found by ADL. Each returns an enclosure of the exact
// image of its argument interval (for sqrt and pow_three_halves: of the argument's
// intersection with [0, +inf); a certainly negative argument throws).

/// sin over any interval: endpoint enclosures from a proven Taylor evaluation (|x| <=
/// 2^20) or MPFR, plus ±1 when the interval may contain an extremum.
Interval sin(const Interval& x);
/// cos over any interval, as sin.
Interval cos(const Interval& x);
/// atan over any interval (monotone; endpoint enclosures proven as for sin).
Interval atan(const Interval& x);
/// tanh over any interval (monotone; endpoints from MPFR, about 2 µs per call).
Interval tanh(const Interval& x);
/// sqrt: IEEE sqrt is correctly rounded in every rounding mode, so Boost's sqrt
/// under IntervalRounding is a proven enclosure (tested against MPFR).
Interval sqrt(const Interval& x);
/// x², tight for intervals containing 0 (unlike x*x).
Interval sqr(const Interval& x);
/// |v| ≤ this for every v in x: the upper end of |x| (exact).
inline double mag(const Interval& x) {
  return std::max(std::fabs(x.lower()), std::fabs(x.upper()));
}
/// x^(3/2) = x·sqrt(x), monotone on [0, +inf).
Interval pow_three_halves(const Interval& x);
/// x^(3/2) for double: the same formula, so templated code can call it for any T.
inline double pow_three_halves(double x) { return x * std::sqrt(x); }
/// sqr for double, for templated code.
inline double sqr(double x) { return x * x; }

/// Prints [lower, upper] with 17 significant digits (enough to read back the doubles).
std::ostream& operator<<(std::ostream& os, const Interval& x);

/// The rounding mode of double arithmetic on this thread: FE_TONEAREST, FE_UPWARD,
/// FE_DOWNWARD or FE_TOWARDZERO. On x86-64 it is read from MXCSR, the register SSE doubles
/// round by and the only one this library switches; glibc's fegetround() reads the x87
/// control word there, so it cannot see a mode set by ldmxcsr or _mm_setcsr.
int current_rounding_mode();

/// Checks at run time that directed rounding works (1/3, sqrt 2 and an inexact sum are
/// bracketed strictly, verified with exact MPFR arithmetic; elementary functions bracket
/// MPFR values), that the caller's mode is to nearest (upward inside an
/// UpwardRoundingScope): decimal input and printed values assume it, so another mode means
/// something changed it for good; and that the caller's mode is restored. Modes are read by
/// current_rounding_mode(). certify refuses to run when it returns false.
bool rounding_self_test();

namespace interval_detail {
// Point enclosures, exposed for tests and benchmarks. The *_fast variants return false
// (leaving *out untouched) when they cannot give a tight result; they are always sound.
bool sin_point_fast(double x, Interval* out);
bool cos_point_fast(double x, Interval* out);
bool atan_point_fast(double x, Interval* out);
Interval sin_point_mpfr(double x);
Interval cos_point_mpfr(double x);
Interval atan_point_mpfr(double x);
/// Point enclosures as used by sin/cos/atan (fast path, else MPFR).
Interval sin_point(double x);
Interval cos_point(double x);
Interval atan_point(double x);
}  // namespace interval_detail

}  // namespace skateproof
