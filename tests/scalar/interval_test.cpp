// Tests of skateproof::Interval in the manner of Arb's: every elementary function
// against MPFR at 153 bits (100 bits more than double) on random and adversarial
// intervals; containment must hold at every sample point, zero misses.
#include "skateproof/scalar/interval.hpp"

#include <mpfr.h>

#include <catch2/catch.hpp>
#include <cfenv>
#include <climits>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

namespace {

using skateproof::Interval;
namespace detail = skateproof::interval_detail;

constexpr mpfr_prec_t kRefPrec = 153;  // 53 + 100 extra bits
constexpr std::uint64_t kSeed = 0x5ca7e900f2018ull;

// Width of a point enclosure, in ulps of its larger bound. Fast path, sin/cos: the
// reduced argument r is known to <= 4 ulps (else MPFR, 1 ulp), the Horner sum to ~2,
// the final product and sign/binade effects (an upper bound rounding up to 1.0 has
// twice the ulp of the values below it) add the rest: at most 8. atan: 1/x, the table
// step u = (t - c)/(1 + tc) and the final sum, at most 8 as well. Measured maxima on the
// inputs below: sin 7, cos 7, atan 5.
constexpr double kPointWidthUlps = 8.0;

// A 153-bit MPFR scratch value.
struct Ref {
  mpfr_t v, t;
  Ref() { mpfr_inits2(kRefPrec, v, t, static_cast<mpfr_ptr>(nullptr)); }
  ~Ref() { mpfr_clears(v, t, static_cast<mpfr_ptr>(nullptr)); }
  Ref(const Ref&) = delete;
  Ref& operator=(const Ref&) = delete;
};

enum class Fn { kSin, kCos, kAtan, kSqrt, kPow32, kTanh };

const char* name(Fn f) {
  switch (f) {
    case Fn::kSin:
      return "sin";
    case Fn::kCos:
      return "cos";
    case Fn::kAtan:
      return "atan";
    case Fn::kSqrt:
      return "sqrt";
    case Fn::kPow32:
      return "pow_three_halves";
    default:
      return "tanh";
  }
}

Interval eval(Fn f, const Interval& x) {
  switch (f) {
    case Fn::kSin:
      return sin(x);
    case Fn::kCos:
      return cos(x);
    case Fn::kAtan:
      return atan(x);
    case Fn::kSqrt:
      return sqrt(x);
    case Fn::kPow32:
      return pow_three_halves(x);
    default:
      return tanh(x);
  }
}

// f(p) at 153 bits into r.v (p a double inside the domain).
void reference(Fn f, double p, Ref& r) {
  mpfr_set_d(r.t, p, MPFR_RNDN);  // exact
  switch (f) {
    case Fn::kSin:
      mpfr_sin(r.v, r.t, MPFR_RNDN);
      break;
    case Fn::kCos:
      mpfr_cos(r.v, r.t, MPFR_RNDN);
      break;
    case Fn::kAtan:
      mpfr_atan(r.v, r.t, MPFR_RNDN);
      break;
    case Fn::kSqrt:
      mpfr_sqrt(r.v, r.t, MPFR_RNDN);
      break;
    case Fn::kPow32:
      mpfr_sqrt(r.v, r.t, MPFR_RNDN);
      mpfr_mul(r.v, r.v, r.t, MPFR_RNDN);
      break;
    default:
      mpfr_tanh(r.v, r.t, MPFR_RNDN);
      break;
  }
}

bool contains(const Interval& i, const mpfr_t v) {
  return mpfr_cmp_d(v, i.lower()) >= 0 && mpfr_cmp_d(v, i.upper()) <= 0;
}

// Counts sample points of [a, b] whose 153-bit value lies outside f([a, b]): both
// endpoints and `interior` random interior points. Reports the first miss.
class Checker {
 public:
  explicit Checker(Fn f) : f_(f), rng_(kSeed + static_cast<std::uint64_t>(f)) {}

  void check(double a, double b, int interior = 1) {
    ++intervals_;
    const Interval x(a, b);
    const Interval y = eval(f_, x);
    sample(x, y, a);
    if (b != a) sample(x, y, b);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < interior && a != b; ++i) {
      const double t = u(rng_);
      double p = a * (1.0 - t) + b * t;  // no overflow for huge a, b
      if (!(p >= a)) p = a;
      if (!(p <= b)) p = b;
      if (std::isfinite(p)) sample(x, y, p);
    }
  }

  long misses() const { return misses_; }
  long intervals() const { return intervals_; }
  long samples() const { return samples_; }
  const std::string& first_miss() const { return first_; }
  std::mt19937_64& rng() { return rng_; }

 private:
  void sample(const Interval& x, const Interval& y, double p) {
    if (!std::isfinite(p)) return;
    ++samples_;
    reference(f_, p, ref_);
    if (!contains(y, ref_.v)) {
      if (misses_++ == 0) {
        char buf[256];
        std::snprintf(buf, sizeof buf, "%s([%.17g, %.17g]) = [%.17g, %.17g] misses f(%.17g)",
                      name(f_), x.lower(), x.upper(), y.lower(), y.upper(), p);
        first_ = buf;
      }
    }
  }

  Fn f_;
  std::mt19937_64 rng_;
  Ref ref_;
  long misses_ = 0;
  long intervals_ = 0;
  long samples_ = 0;
  std::string first_;
};

void require_no_miss(const Checker& c) {
  INFO(c.first_miss());
  INFO(c.intervals() << " intervals, " << c.samples() << " sample points");
  REQUIRE(c.misses() == 0);
}

// A random double of magnitude 2^e with e uniform in [emin, emax], random sign.
double log_uniform(std::mt19937_64& g, int emin, int emax, bool signed_value = true) {
  std::uniform_real_distribution<double> e(emin, emax);
  std::uniform_real_distribution<double> m(1.0, 2.0);
  double v = std::ldexp(m(g), static_cast<int>(std::floor(e(g))));
  if (signed_value && (g() & 1)) v = -v;
  return v;
}

// Random intervals: centre from a mixture of scales, width from 0 (10 %) to 2^4.
void random_intervals(Checker& c, long n, double center_scale_log2_max, bool nonnegative) {
  auto& g = c.rng();
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 9);
  for (long i = 0; i < n; ++i) {
    double a;
    switch (pick(g) % 3) {
      case 0:
        a = 8.0 * u(g);
        break;
      case 1:
        a = 1000.0 * u(g);
        break;
      default:
        a = log_uniform(g, -40, static_cast<int>(center_scale_log2_max));
        break;
    }
    if (nonnegative) a = std::fabs(a);
    double b = a;
    if (pick(g) != 0)
      b = a + log_uniform(g, -52, 4, false) * std::fmax(1.0, std::fabs(a)) *
                  (pick(g) < 5 ? 0x1p-40 : 1.0);
    c.check(a, b, 2);
  }
}

double next_up(double x) { return std::nextafter(x, std::numeric_limits<double>::infinity()); }
double next_down(double x) { return std::nextafter(x, -std::numeric_limits<double>::infinity()); }

double ulp_of(const Interval& y) {
  const double m = std::fmax(std::fabs(y.lower()), std::fabs(y.upper()));
  return next_up(m) - m;
}

// Nearest double to k·π/2.
double nearest_k_half_pi(long k, Ref& r) {
  mpfr_const_pi(r.v, MPFR_RNDN);
  mpfr_mul_si(r.v, r.v, k, MPFR_RNDN);
  mpfr_div_2ui(r.v, r.v, 1, MPFR_RNDN);
  return mpfr_get_d(r.v, MPFR_RNDN);
}

template <class T>
concept LessComparable = requires(T a, T b) {
  a < b;
};
template <class T>
concept EqualComparable = requires(T a, T b) {
  a == b;
};
template <class T>
concept CertainlyComparable = requires(T a, T b) {
  cerlt(a, b);
  poslt(a, b);
};

}  // namespace

// Default comparisons are deleted (documented choice); the explicit ones work.
static_assert(!LessComparable<Interval>);
static_assert(!EqualComparable<Interval>);
static_assert(CertainlyComparable<Interval>);

TEST_CASE("directed rounding works at run time", "[interval]") {
  REQUIRE(skateproof::rounding_self_test());
  REQUIRE(skateproof::current_rounding_mode() == FE_TONEAREST);  // MXCSR, not x87
}

TEST_CASE("explicit comparisons decide only what is certain", "[interval]") {
  const Interval a(1.0, 2.0);
  const Interval b(1.5, 3.0);
  const Interval c(2.5, 3.0);
  CHECK_FALSE(cerlt(a, b));
  CHECK(poslt(a, b));
  CHECK(cerlt(a, c));
  CHECK(cergt(c, 0.0));
  CHECK_FALSE(cergt(Interval(-1.0, 1.0), 0.0));
}

TEST_CASE("invalid intervals throw instead of propagating NaN", "[interval]") {
  CHECK_THROWS_AS(Interval(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  CHECK_THROWS(Interval(2.0, 1.0));
  CHECK_THROWS(Interval(1.0) / Interval(0.0));
  CHECK_THROWS(sqrt(Interval(-2.0, -1.0)));
  CHECK_THROWS(pow_three_halves(Interval(-2.0, -1.0)));
  // Division by an interval containing 0 gives the whole line, not a wrong value.
  const Interval q = Interval(1.0) / Interval(-1.0, 1.0);
  CHECK(std::isinf(q.lower()));
  CHECK(std::isinf(q.upper()));
}

TEST_CASE("constants enclose π and p/q with one-ulp width", "[interval]") {
  Ref r;
  mpfr_const_pi(r.v, MPFR_RNDN);
  const Interval pi = skateproof::interval_pi();
  CHECK(contains(pi, r.v));
  CHECK(pi.upper() == next_up(pi.lower()));
  mpfr_mul_2ui(r.t, r.v, 1, MPFR_RNDN);
  CHECK(contains(skateproof::interval_two_pi(), r.t));
  mpfr_div_2ui(r.t, r.v, 1, MPFR_RNDN);
  CHECK(contains(skateproof::interval_half_pi(), r.t));

  const long cases[][2] = {{1, 3},        {-7, 10},      {1, 100},           {2, 3},
                           {LONG_MAX, 3}, {LONG_MIN, 7}, {-1, -3},           {355, 113},
                           {5, 1},        {-12, 4},      {(1L << 53) + 1, 1}};
  for (const auto& pq : cases) {
    const Interval x = skateproof::interval_ratio(pq[0], pq[1]);
    mpfr_set_si(r.t, pq[0], MPFR_RNDN);
    mpfr_div_si(r.v, r.t, pq[1], MPFR_RNDN);
    INFO(pq[0] << "/" << pq[1]);
    CHECK(contains(x, r.v));
    CHECK(x.upper() <= next_up(x.lower()));
    if (mpfr_cmp_d(r.v, x.lower()) == 0) CHECK(x.lower() == x.upper());  // exact ratios
  }
  CHECK_THROWS_AS(skateproof::interval_ratio(1, 0), std::invalid_argument);
}

TEST_CASE("sin: random intervals against MPFR", "[interval]") {
  Checker c(Fn::kSin);
  random_intervals(c, 180000, 25, false);
  require_no_miss(c);
}

TEST_CASE("cos: random intervals against MPFR", "[interval]") {
  Checker c(Fn::kCos);
  random_intervals(c, 180000, 25, false);
  require_no_miss(c);
}

TEST_CASE("atan: random intervals against MPFR", "[interval]") {
  Checker c(Fn::kAtan);
  random_intervals(c, 150000, 1000, false);
  require_no_miss(c);
}

TEST_CASE("sqrt: random intervals against MPFR", "[interval]") {
  Checker c(Fn::kSqrt);
  random_intervals(c, 150000, 1000, true);
  require_no_miss(c);
}

TEST_CASE("pow_three_halves: random intervals against MPFR", "[interval]") {
  Checker c(Fn::kPow32);
  random_intervals(c, 100000, 600, true);
  require_no_miss(c);
}

TEST_CASE("tanh: random intervals against MPFR", "[interval]") {
  Checker c(Fn::kTanh);
  random_intervals(c, 20000, 12, false);
  require_no_miss(c);
}

TEST_CASE("sin, cos: nearest doubles to k·π/2 and their neighbours", "[interval]") {
  Checker s(Fn::kSin);
  Checker c(Fn::kCos);
  Ref r;
  std::mt19937_64 g(kSeed);
  std::uniform_int_distribution<long> big_k(2001, 1000000);
  std::vector<long> ks;
  for (long k = 1; k <= 2000; ++k) ks.push_back(k);
  for (int i = 0; i < 8000; ++i) ks.push_back(big_k(g));
  ks.push_back(1000000);
  for (long k : ks) {
    for (long sk : {k, -k}) {
      const double x = nearest_k_half_pi(sk, r);
      const double xm = next_down(x);
      const double xp = next_up(x);
      for (Checker* ch : {&s, &c}) {
        ch->check(x, x);
        ch->check(xm, xm);
        ch->check(xp, xp);
        ch->check(xm, xp, 0);
        ch->check(x, xp, 0);
        ch->check(xm, x, 0);
        ch->check(x - 0.5, x + 1e-12, 1);
      }
    }
  }
  require_no_miss(s);
  require_no_miss(c);
}

TEST_CASE("sin, cos: huge arguments, huge and tiny widths, special points", "[interval]") {
  const double inf = std::numeric_limits<double>::infinity();
  const double dmax = std::numeric_limits<double>::max();
  const double dmin = std::numeric_limits<double>::denorm_min();
  std::vector<double> points = {0.0, -0.0, dmin, -dmin, 1e-300, 0x1p-1022, 1e300, -1e300, 0x1p1023,
                                -0x1p1023, dmax, -dmax, 0x1p20, next_up(0x1p20), next_down(0x1p20),
                                -0x1p20, 0x1p30, 0x1p52, 0x1p53 + 2, 1e22, 1e16, 123456789.0,
                                // Hard cases of double argument reduction (x mod π/2 tiny).
                                6381956970095103.0 * 0x1p797, 5261692873635770.0 * 0x1p499, 8.0227,
                                355.0, 103993.0, 104348.0};
  Checker s(Fn::kSin);
  Checker c(Fn::kCos);
  for (double x : points) {
    for (Checker* ch : {&s, &c}) {
      ch->check(x, x);
      ch->check(next_down(x), x, 0);
      ch->check(x, next_up(x), 0);
      if (std::fabs(x) < 1e290) ch->check(x, x + 3.0, 2);
    }
  }
  std::mt19937_64 g(kSeed + 1);
  for (int i = 0; i < 3000; ++i) {
    const double x = log_uniform(g, 21, 1023);
    for (Checker* ch : {&s, &c}) {
      ch->check(x, x);
      if (i < 300) ch->check(x, x + std::fabs(x) * 1e-15, 1);
    }
  }
  require_no_miss(s);
  require_no_miss(c);

  const Interval whole(-inf, inf);
  CHECK(sin(whole).lower() == -1.0);
  CHECK(sin(whole).upper() == 1.0);
  CHECK(cos(Interval(-1e300, 1e300)).lower() == -1.0);
  CHECK(cos(Interval(0.0, 1e300)).upper() == 1.0);
  CHECK(sin(Interval(0.0, inf)).lower() == -1.0);
  // Width just under 2π around a maximum: the lower bound is above -1.
  const Interval hp = skateproof::interval_half_pi();
  const Interval near_full = sin(Interval(hp.lower() - 3.1, hp.upper() + 3.1));
  CHECK(near_full.upper() == 1.0);
  CHECK(near_full.lower() > -1.0);
  // Monotone pieces stay tight (no ±1 added).
  const Interval piece = sin(Interval(0.1, 1.5));
  CHECK(piece.upper() < 1.0);
  CHECK(piece.lower() < std::sin(0.1));
  CHECK(cos(Interval(0.1, 3.0)).upper() < 1.0);
  CHECK(cos(Interval(-0.1, 3.0)).upper() == 1.0);
}

TEST_CASE("atan, sqrt, x^(3/2): adversarial arguments", "[interval]") {
  const double inf = std::numeric_limits<double>::infinity();
  const double dmax = std::numeric_limits<double>::max();
  const double dmin = std::numeric_limits<double>::denorm_min();
  std::vector<double> points = {
      0.0,          dmin,           0x1p-1022, 1e-300, 1e-8, 0.0625, 0.125, 0.1875, 0.99,     1.0,
      next_up(1.0), next_down(1.0), 1.01,      2.0,    7.9,  8.0,    1e8,   1e300,  0x1p1023, dmax};
  Checker a(Fn::kAtan);
  Checker q(Fn::kSqrt);
  Checker p(Fn::kPow32);
  for (double x : points) {
    for (double sx : {x, -x}) {
      a.check(sx, sx);
      a.check(next_down(sx), sx, 0);
      a.check(sx, next_up(sx), 0);
    }
    for (Checker* ch : {&q, &p}) {
      ch->check(x, x);
      ch->check(x, next_up(x), 0);
      ch->check(0.0, x, 3);
      if (x > 0.0) ch->check(next_down(x), x, 0);
    }
  }
  for (int k = 0; k <= 64; ++k) {  // table points j/8 and neighbours
    const double x = k / 8.0;
    a.check(x, x);
    a.check(next_down(x), next_up(x), 1);
  }
  require_no_miss(a);
  require_no_miss(q);
  require_no_miss(p);

  const Interval hp = skateproof::interval_half_pi();
  const Interval at_inf = atan(Interval(0.0, inf));
  CHECK(at_inf.lower() == 0.0);
  CHECK(at_inf.upper() == hp.upper());
  CHECK(atan(Interval(-inf, inf)).lower() == -hp.upper());
  // x^(3/2) at 0: exactly 0 below, and sqrt restricted to the domain [0, +inf).
  CHECK(pow_three_halves(Interval(0.0, 1.0)).lower() == 0.0);
  CHECK(pow_three_halves(Interval(0.0)).upper() == 0.0);
  CHECK(sqrt(Interval(-1.0, 4.0)).lower() == 0.0);
  CHECK(sqrt(Interval(-1.0, 4.0)).upper() == 2.0);
  CHECK(sqr(Interval(-2.0, 3.0)).lower() == 0.0);
  CHECK(sqr(Interval(-2.0, 3.0)).upper() == 9.0);
}

TEST_CASE("fast point enclosures contain the correctly rounded MPFR ones", "[interval]") {
  std::mt19937_64 g(kSeed + 2);
  long fast_used[3] = {0, 0, 0};
  long bad = 0;
  std::string first;
  for (int i = 0; i < 100000; ++i) {
    const double x = (i % 2) ? log_uniform(g, -30, 20) : std::ldexp(double(g() >> 11), -50);
    Interval f;
    const Interval m[3] = {detail::sin_point_mpfr(x), detail::cos_point_mpfr(x),
                           detail::atan_point_mpfr(x)};
    const bool ok[3] = {detail::sin_point_fast(x, &f), false, false};
    Interval fs = f;
    Interval fc, fa;
    const bool okc = detail::cos_point_fast(x, &fc);
    const bool oka = detail::atan_point_fast(x, &fa);
    const Interval fv[3] = {fs, fc, fa};
    const bool used[3] = {ok[0], okc, oka};
    for (int j = 0; j < 3; ++j) {
      if (!used[j]) continue;
      ++fast_used[j];
      if (!(fv[j].lower() <= m[j].lower() && fv[j].upper() >= m[j].upper())) {
        if (bad++ == 0) first = "function " + std::to_string(j) + " at " + std::to_string(x);
      }
    }
  }
  INFO(first);
  CHECK(bad == 0);
  // The fast path is the one normally taken (it is what makes sin cost ~60 ns).
  CHECK(fast_used[0] > 99000);
  CHECK(fast_used[1] > 99000);
  CHECK(fast_used[2] == 100000);
}

TEST_CASE("point enclosures are at most a few ulps wide", "[interval]") {
  std::mt19937_64 g(kSeed + 3);
  std::uniform_real_distribution<double> u(-50.0, 50.0);
  double worst[3] = {0.0, 0.0, 0.0};
  for (int i = 0; i < 100000; ++i) {
    const double x = (i % 4 == 0) ? log_uniform(g, -60, 40) : u(g);
    const Interval y[3] = {sin(Interval(x)), cos(Interval(x)), atan(Interval(x))};
    for (int j = 0; j < 3; ++j) {
      const double w = (y[j].upper() - y[j].lower()) / ulp_of(y[j]);
      worst[j] = std::fmax(worst[j], w);
    }
  }
  Ref r;
  for (long k = 1; k <= 3000; ++k) {  // near zeros of sin and cos
    const double x = nearest_k_half_pi(k, r);
    const Interval y[2] = {sin(Interval(x)), cos(Interval(x))};
    for (int j = 0; j < 2; ++j) {
      worst[j] = std::fmax(worst[j], (y[j].upper() - y[j].lower()) / ulp_of(y[j]));
    }
  }
  INFO("worst widths in ulps: sin " << worst[0] << ", cos " << worst[1] << ", atan " << worst[2]);
  CHECK(worst[0] <= kPointWidthUlps);
  CHECK(worst[1] <= kPointWidthUlps);
  CHECK(worst[2] <= kPointWidthUlps);
}

TEST_CASE("width shrinks with the argument interval", "[interval]") {
  for (double w : {1e-1, 1e-3, 1e-6, 1e-9}) {
    const Interval s = sin(Interval(0.7, 0.7 + w));
    const Interval a = atan(Interval(0.7, 0.7 + w));
    // Lipschitz 1 plus a few ulps of rounding.
    CHECK(s.upper() - s.lower() <= w + 1e-15);
    CHECK(a.upper() - a.lower() <= w + 1e-15);
  }
}

TEST_CASE("identities: sin² + cos² ∋ 1, tan(atan x) ∋ x", "[interval]") {
  std::mt19937_64 g(kSeed + 4);
  long bad = 0;
  for (int i = 0; i < 100000; ++i) {
    const double a = log_uniform(g, -20, 30);
    const double b = (i % 3 == 0) ? a : a + log_uniform(g, -50, 3, false);
    const Interval x(a, b);
    const Interval one = sqr(sin(x)) + sqr(cos(x));
    if (!(one.lower() <= 1.0 && one.upper() >= 1.0)) ++bad;
    const Interval t = atan(Interval(a));
    const Interval tan_t = sin(t) / cos(t);  // cos(atan a) > 0
    if (!(tan_t.lower() <= a && tan_t.upper() >= a)) ++bad;
  }
  CHECK(bad == 0);
}

TEST_CASE("elementary functions are thread-safe", "[interval]") {
  // Fast path and MPFR path (huge arguments) concurrently; results must not depend on
  // the thread (thread-local MPFR scratch).
  auto work = [](int seed, std::vector<double>* out) {
    std::mt19937_64 g(kSeed + 10 + static_cast<std::uint64_t>(seed % 2));
    for (int i = 0; i < 3000; ++i) {
      const double x = (i % 2) ? log_uniform(g, 21, 1000) : log_uniform(g, -10, 10);
      const Interval y = sin(Interval(x)) + cos(Interval(x)) + atan(Interval(x));
      out->push_back(y.lower());
      out->push_back(y.upper());
    }
  };
  std::vector<std::vector<double>> results(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) threads.emplace_back(work, t, &results[t]);
  for (auto& th : threads) th.join();
  CHECK(results[0] == results[2]);
  CHECK(results[1] == results[3]);
  REQUIRE(skateproof::current_rounding_mode() == FE_TONEAREST);  // MXCSR, not x87
}

TEST_CASE("UpwardRoundingScope: the same enclosures, and the caller's mode restored",
          "[interval]") {
  // Inside the scope, operations skip their mode switches (interval.hpp); every result must
  // be bit-identical to the one computed with the switches, and the mode must come back.
  std::mt19937_64 rng(71);
  std::uniform_real_distribution<double> u(-8.0, 8.0), w(0.0, 0.5);
  auto draw = [&] {
    const double a = u(rng);
    return Interval(a, a + w(rng));
  };
  auto ops = [](const Interval& x, const Interval& y) {
    const Interval pos = Interval(1.0) + sqr(y);
    return std::vector<Interval>{x + y,
                                 x - y,
                                 x * y,
                                 x / pos,
                                 sqrt(pos),
                                 sqr(x),
                                 sin(x),
                                 cos(y),
                                 atan(x),
                                 pow_three_halves(pos),
                                 median(x) * Interval(3.0) / Interval(7.0)};
  };
  for (int i = 0; i < 20000; ++i) {
    const Interval x = draw(), y = draw();
    const std::vector<Interval> outside = ops(x, y);
    std::vector<Interval> inside;
    {
      const skateproof::UpwardRoundingScope scope;
      const skateproof::UpwardRoundingScope nested;
      inside = ops(x, y);
    }
    for (std::size_t k = 0; k < outside.size(); ++k) {
      CHECK(inside[k].lower() == outside[k].lower());
      CHECK(inside[k].upper() == outside[k].upper());
    }
  }
#if defined(__x86_64__) && defined(__SSE2__)
  // fegetround reads the x87 control word; SSE doubles round by MXCSR.
  auto mxcsr_rc = [] {
    unsigned int m;
    skateproof::SseRoundingControl::get_rounding_mode(m);
    return m & 0x6000u;
  };
  CHECK(mxcsr_rc() == 0x0000u);  // to nearest
  {
    const skateproof::UpwardRoundingScope scope;
    CHECK(mxcsr_rc() == 0x4000u);  // upward
    CHECK(skateproof::rounding_self_test());
  }
  CHECK(mxcsr_rc() == 0x0000u);
#endif
}
