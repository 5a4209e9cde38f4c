// Benchmark of skateproof::Interval: ns per call of arithmetic (rounded_arith_opp vs
// rounded_arith_std, both with save_state) and of the elementary functions (fast path
// vs MPFR endpoints). Prints one line per figure; not a test.
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "skateproof/scalar/interval.hpp"

namespace {

namespace bni = boost::numeric::interval_lib;
using skateproof::Interval;
struct StdRounding
    : bni::save_state<bni::rounded_arith_std<double, skateproof::SseRoundingControl>> {};
using IntervalStd =
    boost::numeric::interval<double, bni::policies<StdRounding, skateproof::IntervalChecking>>;
// The same policies with glibc's fesetround (Boost's default control).
struct OppC99 : bni::save_state<bni::rounded_arith_opp<double>> {};
struct StdC99 : bni::save_state<bni::rounded_arith_std<double>> {};
using IntervalOppC99 =
    boost::numeric::interval<double, bni::policies<OppC99, skateproof::IntervalChecking>>;
using IntervalStdC99 =
    boost::numeric::interval<double, bni::policies<StdC99, skateproof::IntervalChecking>>;

constexpr int kN = 4096;
volatile double g_sink = 0.0;

template <typename F>
double time_ns(F&& f, long reps) {
  const auto t0 = std::chrono::steady_clock::now();
  double acc = 0.0;
  for (long i = 0; i < reps; ++i) acc += f(static_cast<int>(i % kN));
  const auto t1 = std::chrono::steady_clock::now();
  g_sink = g_sink + acc;
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / static_cast<double>(reps);
}

void report(const char* what, double ns) { std::printf("%-44s %9.1f ns/call\n", what, ns); }

}  // namespace

int main() {
  std::mt19937_64 rng(20180301);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  std::uniform_real_distribution<double> upos(0.1, 4.0);
  std::vector<double> a(kN), b(kN), w(kN);
  for (int i = 0; i < kN; ++i) {
    a[i] = u(rng);
    b[i] = upos(rng);
    w[i] = a[i] + 1e-3;
  }
  std::vector<Interval> ia(kN), ib(kN), iw(kN);
  std::vector<IntervalStd> sa(kN), sb(kN);
  std::vector<IntervalOppC99> ca(kN), cb(kN);
  std::vector<IntervalStdC99> da(kN), db(kN);
  for (int i = 0; i < kN; ++i) {
    ia[i] = Interval(a[i], a[i] + 1e-9);
    ib[i] = Interval(b[i], b[i] + 1e-9);
    iw[i] = Interval(a[i], w[i]);
    sa[i] = IntervalStd(a[i], a[i] + 1e-9);
    sb[i] = IntervalStd(b[i], b[i] + 1e-9);
    ca[i] = IntervalOppC99(a[i], a[i] + 1e-9);
    cb[i] = IntervalOppC99(b[i], b[i] + 1e-9);
    da[i] = IntervalStdC99(a[i], a[i] + 1e-9);
    db[i] = IntervalStdC99(b[i], b[i] + 1e-9);
  }
  const long reps = 4'000'000;
  const long slow = 200'000;

  report("add  (opp, fesetround)", time_ns([&](int i) { return (ca[i] + cb[i]).lower(); }, reps));
  report("add  (std, fesetround)", time_ns([&](int i) { return (da[i] + db[i]).lower(); }, reps));
  report("mul  (opp, fesetround)", time_ns([&](int i) { return (ca[i] * cb[i]).lower(); }, reps));
  report("mul  (std, fesetround)", time_ns([&](int i) { return (da[i] * db[i]).lower(); }, reps));
  report("add  (opp, MXCSR) [Interval]",
         time_ns([&](int i) { return (ia[i] + ib[i]).lower(); }, reps));
  report("add  (std, MXCSR)", time_ns([&](int i) { return (sa[i] + sb[i]).lower(); }, reps));
  report("mul  (opp, MXCSR) [Interval]",
         time_ns([&](int i) { return (ia[i] * ib[i]).lower(); }, reps));
  report("mul  (std, MXCSR)", time_ns([&](int i) { return (sa[i] * sb[i]).lower(); }, reps));
  report("div  (opp, MXCSR) [Interval]",
         time_ns([&](int i) { return (ia[i] / ib[i]).lower(); }, reps));
  report("div  (std, MXCSR)", time_ns([&](int i) { return (sa[i] / sb[i]).lower(); }, reps));
  report("sqrt (opp)", time_ns([&](int i) { return sqrt(ib[i]).lower(); }, reps));
  report("sqrt (std)", time_ns([&](int i) { return boost::numeric::sqrt(sb[i]).lower(); }, reps));
  report("sqr", time_ns([&](int i) { return sqr(ia[i]).lower(); }, reps));
  report("pow_three_halves", time_ns([&](int i) { return pow_three_halves(ib[i]).lower(); }, reps));

  using namespace skateproof::interval_detail;
  report("sin point, fast path", time_ns(
                                     [&](int i) {
                                       Interval v;
                                       sin_point_fast(a[i], &v);
                                       return v.lower();
                                     },
                                     reps));
  report("cos point, fast path", time_ns(
                                     [&](int i) {
                                       Interval v;
                                       cos_point_fast(a[i], &v);
                                       return v.lower();
                                     },
                                     reps));
  report("atan point, fast path", time_ns(
                                      [&](int i) {
                                        Interval v;
                                        atan_point_fast(a[i], &v);
                                        return v.lower();
                                      },
                                      reps));
  report("sin point, MPFR", time_ns([&](int i) { return sin_point_mpfr(a[i]).lower(); }, slow));
  report("cos point, MPFR", time_ns([&](int i) { return cos_point_mpfr(a[i]).lower(); }, slow));
  report("atan point, MPFR", time_ns([&](int i) { return atan_point_mpfr(a[i]).lower(); }, slow));
  report("sin  of [x, x+1e-9]", time_ns([&](int i) { return sin(ia[i]).lower(); }, reps));
  report("cos  of [x, x+1e-9]", time_ns([&](int i) { return cos(ia[i]).lower(); }, reps));
  report("atan of [x, x+1e-9]", time_ns([&](int i) { return atan(ia[i]).lower(); }, reps));
  report("sin  of [x, x+1e-3]", time_ns([&](int i) { return sin(iw[i]).lower(); }, reps));
  report("sin  of point x", time_ns([&](int i) { return sin(Interval(a[i])).lower(); }, reps));
  report("sin  of point 1e300+i (MPFR path)",
         time_ns([&](int i) { return sin(Interval(1e300 + 1e285 * i)).lower(); }, slow));
  report("sin  of [x, x+1e-9], x ~ 2^30 (MPFR path)",
         time_ns([&](int i) { return sin(Interval(0x1p30 + a[i], 0x1p30 + a[i] + 1e-6)).lower(); },
                 slow / 10));
  report("tanh of [x, x+1e-9] (MPFR)", time_ns([&](int i) { return tanh(ia[i]).lower(); }, slow));
  report("rounding_self_test",
         time_ns([&](int) { return skateproof::rounding_self_test() ? 1.0 : 0.0; }, 2000));
  return 0;
}
