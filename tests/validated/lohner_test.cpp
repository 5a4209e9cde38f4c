// The validated integrator (validated/lohner.hpp) on ODEs with known solutions: each step's
// enclosure must contain the closed form, evaluated with MPFR at 256 bits and rounded outward
// to doubles (so "contains" is decided exactly: the two doubles around the true value lie in
// the enclosure iff the true value does), its width must behave as Lohner's method predicts (no
// wrapping blow-up on a rotation), and a deliberately wrong Taylor coefficient must make the
// containment fail.
#include <catch2/catch.hpp>
#include <mpfr.h>

#include <cmath>
#include <functional>

#include "skateproof/validated/lohner.hpp"

using skateproof::Interval;
namespace v = skateproof::validated;

namespace {

bool inside(const Interval& truth, const Interval& enclosure) {
  return enclosure.lower() <= truth.lower() && truth.upper() <= enclosure.upper();
}

// A real number at 256 bits (MPFR), for closed forms.
class Mp {
 public:
  Mp(double x = 0) { mpfr_init2(v_, 256), mpfr_set_d(v_, x, MPFR_RNDN); }
  Mp(const Mp& o) { mpfr_init2(v_, 256), mpfr_set(v_, o.v_, MPFR_RNDN); }
  Mp& operator=(const Mp& o) {
    mpfr_set(v_, o.v_, MPFR_RNDN);
    return *this;
  }
  ~Mp() { mpfr_clear(v_); }
  using Op = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_srcptr, mpfr_rnd_t);
  using Fn = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t);
  static Mp bin(Op op, const Mp& a, const Mp& b) {
    Mp r;
    op(r.v_, a.v_, b.v_, MPFR_RNDN);
    return r;
  }
  Mp fn(Fn f) const {
    Mp r;
    f(r.v_, v_, MPFR_RNDN);
    return r;
  }
  friend Mp operator+(const Mp& a, const Mp& b) { return bin(mpfr_add, a, b); }
  friend Mp operator-(const Mp& a, const Mp& b) { return bin(mpfr_sub, a, b); }
  friend Mp operator*(const Mp& a, const Mp& b) { return bin(mpfr_mul, a, b); }
  friend Mp operator/(const Mp& a, const Mp& b) { return bin(mpfr_div, a, b); }
  /// The doubles around the value, widened by 2^-200 relative + 2^-250 (far above the few
  /// 256-bit roundings of a closed form).
  Interval enclosure() const {
    Mp e = fn(mpfr_abs), lo, hi;
    mpfr_mul_2si(e.v_, e.v_, -200, MPFR_RNDU);
    Mp tiny(1.0);
    mpfr_mul_2si(tiny.v_, tiny.v_, -250, MPFR_RNDN);
    e = e + tiny;
    lo = *this - e;
    hi = *this + e;
    return Interval(mpfr_get_d(lo.v_, MPFR_RNDD), mpfr_get_d(hi.v_, MPFR_RNDU));
  }

 private:
  mpfr_t v_;
};
Mp msin(const Mp& x) { return x.fn(mpfr_sin); }
Mp mcos(const Mp& x) { return x.fn(mpfr_cos); }

// x1' = x2, x2' = −4 x1, x3' = x1 + x2 (linear): x1 = cos 2t, x2 = −2 sin 2t,
// x3 = sin(2t)/2 + cos(2t) − 1 from x(0) = (1, 0, 0).
struct Linear {
  template <class T>
  void operator()(const T&, const std::array<T, 3>& x, std::array<T, 3>& dx) const {
    dx[0] = x[1];
    dx[1] = -4.0 * x[0];
    dx[2] = x[0] + x[1];
  }
  static std::array<Interval, 3> exact(double t) {
    const Mp s = msin(Mp(2) * Mp(t)), c = mcos(Mp(2) * Mp(t));
    return {c.enclosure(), (Mp(-2) * s).enclosure(), (s / Mp(2) + c - Mp(1)).enclosure()};
  }
};

// Harmonic oscillator x' = y, y' = −x: (cos t, −sin t) from (1, 0); a rotation, the classic
// wrapping-effect test.
struct Oscillator {
  template <class T>
  void operator()(const T&, const std::array<T, 2>& x, std::array<T, 2>& dx) const {
    dx[0] = x[1];
    dx[1] = -x[0];
  }
};

// The unicycle on SE(2), x' = v cos θ, y' = v sin θ, θ' = ω: the flow of a left-invariant field,
// x = x0 + (v/ω)(sin(θ0 + ωt) − sin θ0), y = y0 − (v/ω)(cos(θ0 + ωt) − cos θ0).
struct Unicycle {
  double v = 1.5, w = 0.7;
  template <class T>
  void operator()(const T&, const std::array<T, 3>& x, std::array<T, 3>& dx) const {
    dx[0] = v * cos(x[2]);
    dx[1] = v * sin(x[2]);
    dx[2] = T(w) + 0.0 * x[2];
  }
  std::array<Interval, 3> exact(const std::array<double, 3>& x0, double t) const {
    const Mp th0(x0[2]), th = th0 + Mp(w) * Mp(t), r = Mp(v) / Mp(w);
    return {(Mp(x0[0]) + r * (msin(th) - msin(th0))).enclosure(),
            (Mp(x0[1]) - r * (mcos(th) - mcos(th0))).enclosure(), th.enclosure()};
  }
};

template <int N>
v::LohnerSet<N> point(const std::array<double, N>& x) {
  v::IVec<N> b;
  for (int i = 0; i < N; ++i) b[std::size_t(i)] = Interval(x[std::size_t(i)]);
  return v::LohnerSet<N>::from_box(b);
}

}  // namespace

TEST_CASE("validated: a linear system is enclosed at every step", "[validated]") {
  const Linear f;
  const auto run = v::integrate<3>([&](double) -> const Linear& { return f; }, 0.0, 10.0,
                                   point<3>({1.0, 0.0, 0.0}), v::Options{});
  REQUIRE(run.complete);
  REQUIRE(run.steps.size() > 10);
  for (const auto& s : run.steps) {
    const auto ex = Linear::exact(s.t1);
    for (int i = 0; i < 3; ++i) {
      INFO("t = " << s.t1 << ", x" << i + 1 << " = " << ex[std::size_t(i)] << " in "
                  << s.end[std::size_t(i)]);
      REQUIRE(inside(ex[std::size_t(i)], s.end[std::size_t(i)]));
      REQUIRE(inside(ex[std::size_t(i)], s.tube[std::size_t(i)]));
    }
  }
  CHECK(run.final.max_width() < 1e-11);
  // Dense output inside each step, for both Jacobian enclosures.
  for (const v::Jacobian jac : {v::Jacobian::kTaylor, v::Jacobian::kFirstOrder}) {
    v::Options o;
    o.jacobian = jac;
    const auto r = v::integrate<3>([&](double) -> const Linear& { return f; }, 0.0, 3.0,
                                   point<3>({1.0, 0.0, 0.0}), o);
    REQUIRE(r.complete);
    for (const auto& s : r.steps) {
      const double tm = 0.5 * (s.t0 + s.t1);
      const auto ex = Linear::exact(tm);
      const auto in = s.at(tm);
      for (int i = 0; i < 3; ++i) {
        REQUIRE(inside(ex[std::size_t(i)], in[std::size_t(i)]));
        REQUIRE(width(in[std::size_t(i)]) < 1e-9);
      }
    }
    CHECK(r.final.max_width() < 1e-9);
  }
}

TEST_CASE("validated: the oscillator's box does not wrap (QR), its point stays thin",
          "[validated]") {
  const Oscillator f;
  const auto at = [&](double) -> const Oscillator& { return f; };
  // From a point: width grows no faster than linearly in t (rounding errors, Lohner).
  const auto p = v::integrate<2>(at, 0.0, 40.0, point<2>({1.0, 0.0}), v::Options{}, {10.0});
  REQUIRE(p.complete);
  double w10 = 0;
  for (const auto& s : p.steps) {
    REQUIRE(inside(mcos(Mp(s.t1)).enclosure(), s.end[0]));
    REQUIRE(inside((Mp(0) - msin(Mp(s.t1))).enclosure(), s.end[1]));
    if (s.t1 == 10.0) w10 = std::max(width(s.end[0]), width(s.end[1]));
  }
  REQUIRE(w10 > 0);
  const double w40 = p.final.max_width();
  INFO("width at t = 10: " << w10 << ", at t = 40: " << w40);
  CHECK(w40 < 1e-11);
  CHECK(w40 < 8 * w10);
  // From a box of radius 1e-6: a rotation keeps its size; naive interval steps would double
  // the width every few steps. The hull of the rotated square is at most √2 times wider.
  v::IVec<2> box{Interval(1 - 1e-6, 1 + 1e-6), Interval(-1e-6, 1e-6)};
  const auto b = v::integrate<2>(at, 0.0, 30.0, v::LohnerSet<2>::from_box(box), v::Options{});
  REQUIRE(b.complete);
  for (const auto& s : b.steps) {
    INFO("t = " << s.t1 << ": " << s.end[0] << ", " << s.end[1]);
    REQUIRE(width(s.end[0]) < 2e-6 * std::sqrt(2.0) * (1 + 1e-6));
    REQUIRE(width(s.end[1]) < 2e-6 * std::sqrt(2.0) * (1 + 1e-6));
  }
}

TEST_CASE("validated: the unicycle on SE(2), with a breakpoint where omega changes",
          "[validated]") {
  const Unicycle f1{1.5, 0.7}, f2{1.5, -1.3};
  const auto at = [&](double t) -> const Unicycle& { return t < 2.0 ? f1 : f2; };
  const std::array<double, 3> x0{0.3, -0.2, 1.1};
  bool hit = false;
  std::array<Interval, 3> at2{};
  const auto run = v::integrate<3>(at, 0.0, 6.0, point<3>(x0), v::Options{}, {2.0},
                                   [&](const v::StepEnclosure<3>& s) {
                                     if (s.t1 == 2.0) hit = true, at2 = s.end;
                                     return std::string();
                                   });
  REQUIRE(run.complete);
  REQUIRE(hit);  // a step ends exactly at the breakpoint
  // Closed form on each piece: from x0 over [0, 2], then from the exact state at 2.
  const auto ex2 = f1.exact(x0, 2.0);
  for (int i = 0; i < 3; ++i) REQUIRE(inside(ex2[std::size_t(i)], at2[std::size_t(i)]));
  for (const auto& s : run.steps) {
    if (s.t1 > 2.0) break;
    const auto ex = f1.exact(x0, s.t1);
    for (int i = 0; i < 3; ++i) REQUIRE(inside(ex[std::size_t(i)], s.end[std::size_t(i)]));
  }
  // After the breakpoint the flow of f2 from the true state at 2 (inside at2, 1e-14 wide):
  // checked at t = 6 from the midpoint, with the enclosure's width as the allowed spread.
  const std::array<double, 3> m2{median(at2[0]), median(at2[1]), median(at2[2])};
  const auto ex6 = f2.exact(m2, 4.0);
  for (int i = 0; i < 3; ++i) {
    const Interval e = run.final.hull[std::size_t(i)];
    CHECK(std::fabs(median(ex6[std::size_t(i)]) - median(e)) <= width(e) + 1e-12);
  }
  CHECK(run.final.max_width() < 1e-10);
}

TEST_CASE("validated: a wrong Taylor coefficient is caught (must fail)", "[validated]") {
  const Oscillator f;
  const auto at = [&](double) -> const Oscillator& { return f; };
  v::wrong_coefficient_hook = 3;  // the t³ coefficient off by 2⁻¹⁰ relative
  const auto run = v::integrate<2>(at, 0.0, 2.0, point<2>({1.0, 0.0}), v::Options{});
  v::wrong_coefficient_hook = 0;
  REQUIRE(run.complete);
  bool missed = false;
  for (const auto& s : run.steps)
    missed = missed || !inside((Mp(0) - msin(Mp(s.t1))).enclosure(), s.end[1]) ||
             !inside(mcos(Mp(s.t1)).enclosure(), s.end[0]);
  CHECK(missed);
}

// A forced oscillator x1' = x2, x2' = −x1 + 4 x3, driven by a constant x3 (x3' = 0) known to
// ±1e-6: x1 = 4c + (1 − 4c) cos t, x2 = −(1 − 4c) sin t for x3 = c, from (1, 0).
struct Forced {
  template <class T>
  void operator()(const T&, const std::array<T, 3>& x, std::array<T, 3>& dx) const {
    dx[0] = x[1];
    dx[1] = 4.0 * x[2] - x[0];
    dx[2] = 0.0 * x[2];
  }
};

TEST_CASE("validated: a state no other state feeds keeps its own frame (block QR)", "[validated]") {
  // x3 feeds the oscillator, nothing feeds x3: its box stays [c ± 1e-6] (its f is 0; up to
  // the roundings of the set's centre and frame, 1e-9 relative), and the oscillator's width is
  // not mixed back into it. One QR frame over all three states
  // mixes them: x3's width then grows with the oscillator's.
  const Forced f;
  const auto at = [&](double) -> const Forced& { return f; };
  v::IVec<3> box{Interval(1.0), Interval(0.0), Interval(0.5 - 1e-6, 0.5 + 1e-6)};
  const auto run = v::integrate<3>(at, 0.0, 20.0, v::LohnerSet<3>::from_box(box), v::Options{});
  INFO("stopped at " << run.t_reached << ": " << run.stop_reason);
  REQUIRE(run.complete);
  for (const auto& s : run.steps) {
    INFO("t = " << s.t1 << ": x3 in " << s.end[2]);
    REQUIRE(width(s.end[2]) <= 2e-6 * (1 + 1e-9));
    for (const double c : {0.5 - 1e-6, 0.5, 0.5 + 1e-6}) {
      const Mp k(4 * c), ct = mcos(Mp(s.t1)), st = msin(Mp(s.t1));
      REQUIRE(inside((k + (Mp(1) - k) * ct).enclosure(), s.end[0]));
      REQUIRE(inside((Mp(0) - (Mp(1) - k) * st).enclosure(), s.end[1]));
    }
  }
}
