// The tape (scalar/tape.hpp): a vector field recorded once on TapeVar and replayed order by
// order must give the Taylor coefficients that Series<C> (taylor.hpp, itself checked against
// exact series) gives by re-evaluating the formula, for every operation the tape records; its
// SparseJet partials must be AD<N, Interval>'s; dead nodes go, unused inputs stay.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>

#include "skateproof/scalar/tape.hpp"
#include "skateproof/validated/lohner.hpp"

using skateproof::Interval;
using skateproof::SparseJet;
using skateproof::Tape;
using skateproof::TaylorReplay;

namespace {

// Every recorded operation: +, −, ·, / (node and constant operands on either side), x·x (sqr),
// sqrt, sin/cos (one pair), sinh, cosh, tanh, atan; x3 is an input no output uses, and a
// constant sub-expression (folded) and a dead one (pruned).
struct AllOps {
  template <class T>
  void operator()(const T& t, const std::array<T, 4>& x, std::array<T, 4>& dx) const {
    using std::atan;
    using std::cos;
    using std::cosh;
    using std::sin;
    using std::sinh;
    using std::sqrt;
    using std::tanh;
    const T a = x[0], b = x[1], c = x[2];
    const T dead = sin(a * b) / T(3.0);  // no output uses it
    (void)dead;
    const T folded = T(2.0) * T(0.25) + T(1.0);  // constant: 1.5
    dx[0] = b * c - 0.5 * a + folded / (2.0 + a * a) + sin(t);
    dx[1] = cos(a) * sin(a) - sqrt(1.0 + b * b) + tanh(c - t) * 0.3 - 1.0 / (3.0 + c);
    dx[2] = atan(a - b) + cosh(0.5 * c) / 4.0 - sinh(0.2 * b) - (1.0 - c) / 2.0;
    dx[3] = 1.0 - t * 0.5;  // x3 evolves, no output reads it
  }
};

bool overlap(const Interval& a, const Interval& b) {
  return a.lower() <= b.upper() && b.lower() <= a.upper();
}

}  // namespace

TEST_CASE("tape: the replay's Taylor coefficients are Series<C>'s", "[tape]") {
  const AllOps f;
  const Tape tape = skateproof::record_field<4>(f);
  const int K = 10;
  const std::array<double, 4> x0{0.3, -0.7, 0.45, 2.0};
  const double t0 = 0.2;
  // Reference: solution_coefficients on Series (re-evaluation per order).
  std::array<Interval, 4> xi;
  for (int i = 0; i < 4; ++i) xi[std::size_t(i)] = Interval(x0[std::size_t(i)]);
  const auto ref =
      skateproof::validated::solution_coefficients<4, Interval>(f, Interval(t0), xi, K);
  TaylorReplay<Interval> rep(tape);
  rep.run(Interval(t0), xi, K);
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k <= K; ++k) {
      const Interval& a = rep.coefficients()[std::size_t(i)][std::size_t(k)];
      const Interval& b = ref[std::size_t(i)][std::size_t(k)];
      INFO("state " << i << ", order " << k << ": tape " << a << ", series " << b);
      // Both enclose the exact coefficient, from point data: thin and overlapping.
      CHECK(overlap(a, b));
      CHECK(width(a) <= 1e-13 * (1 + std::fabs(b.lower())));
    }
  // In double (no enclosure) the same recurrences agree to rounding.
  std::array<double, 4> xd = x0;
  const auto refd = skateproof::validated::solution_coefficients<4, double>(f, t0, xd, K);
  TaylorReplay<double> repd(tape);
  repd.run(t0, xd, K);
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k <= K; ++k)
      CHECK(repd.coefficients()[std::size_t(i)][std::size_t(k)] ==
            Approx(refd[std::size_t(i)][std::size_t(k)]).epsilon(1e-12).margin(1e-15));
  // x3 = 2 + (t − t0) − ((t − t0)² + 2 t0 (t − t0))/4: its coefficients, though no output
  // reads x3.
  CHECK(repd.coefficients()[3][1] == Approx(1.0 - 0.5 * t0));
  CHECK(repd.coefficients()[3][2] == Approx(-0.25));
}

TEST_CASE("tape: wide interval inputs give enclosures that contain Series<C>'s points", "[tape]") {
  // Over a box, the replay encloses the coefficients of every solution from the box: the
  // coefficients from points inside it lie in the box's.
  const AllOps f;
  const Tape tape = skateproof::record_field<4>(f);
  const int K = 8;
  std::array<Interval, 4> box{Interval(0.29, 0.31), Interval(-0.71, -0.69), Interval(0.44, 0.46),
                              Interval(1.9, 2.1)};
  TaylorReplay<Interval> rep(tape);
  rep.run(Interval(0.19, 0.21), box, K);
  for (double s : {0.0, 0.3, 1.0}) {
    std::array<Interval, 4> p;
    for (int i = 0; i < 4; ++i) {
      const auto& b = box[std::size_t(i)];
      p[std::size_t(i)] = Interval(b.lower() + s * (b.upper() - b.lower()));
    }
    const auto ref = skateproof::validated::solution_coefficients<4, Interval>(
        f, Interval(0.19 + 0.02 * s), p, K);
    for (int i = 0; i < 4; ++i)
      for (int k = 0; k <= K; ++k)
        CHECK(boost::numeric::subset(ref[std::size_t(i)][std::size_t(k)],
                                     rep.coefficients()[std::size_t(i)][std::size_t(k)]));
  }
}

TEST_CASE("tape: SparseJet partials are AD's, and exactly 0 where a node does not depend",
          "[tape]") {
  const AllOps f;
  const Tape tape = skateproof::record_field<4>(f);
  const int K = 6;
  using AD = skateproof::AD<4, Interval>;
  std::array<SparseJet<4>, 4> xj;
  std::array<AD, 4> xa;
  const std::array<double, 4> x0{0.3, -0.7, 0.45, 2.0};
  for (int i = 0; i < 4; ++i) {
    xj[std::size_t(i)] = SparseJet<4>::variable(Interval(x0[std::size_t(i)]), i);
    xa[std::size_t(i)] = skateproof::ad_variable<4, Interval>(Interval(x0[std::size_t(i)]), i);
  }
  TaylorReplay<SparseJet<4>> rj(tape);
  rj.run(SparseJet<4>(Interval(0.2)), xj, K);
  TaylorReplay<AD> ra(tape);
  ra.run(skateproof::ad_constant<4, Interval>(Interval(0.2)), xa, K);
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k <= K; ++k) {
      const auto& j = rj.coefficients()[std::size_t(i)][std::size_t(k)];
      const auto& a = ra.coefficients()[std::size_t(i)][std::size_t(k)];
      CHECK(overlap(j.value(), a.value()));
      for (int d = 0; d < 4; ++d) {
        INFO("state " << i << ", order " << k << ", d/dx" << d);
        CHECK(overlap(j.derivative(d), a.derivatives()(d)));
        CHECK(width(j.derivative(d)) <= 1e-12 * (1 + std::fabs(a.derivatives()(d).lower())));
      }
    }
  // No output depends on x3: its partial is exactly 0 (outside the mask) at every order.
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k <= K; ++k)
      CHECK(((rj.coefficients()[std::size_t(i)][std::size_t(k)].mask >> 3) & 1u) == 0u);
}

TEST_CASE("tape: constants fold, dead nodes go, sin and cos of one operand share a pair",
          "[tape]") {
  const AllOps f;
  const Tape tape = skateproof::record_field<4>(f);
  int sin_pairs = 0, consts_with_value = 0;
  for (std::size_t j = 0; j < tape.nodes.size(); ++j) {
    if (tape.nodes[j].op == skateproof::tape_detail::Op::kSin) ++sin_pairs;
    if (tape.nodes[j].op == skateproof::tape_detail::Op::kConst &&
        tape.constant[j].lower() == 1.5 && tape.constant[j].upper() == 1.5)
      ++consts_with_value;
  }
  // sin(t), the pair of a (cos a · sin a): 2; the dead sin(a·b) is gone.
  CHECK(sin_pairs == 2);
  CHECK(consts_with_value == 1);    // 2 · 0.25 + 1 folded into one node
  for (const auto& n : tape.nodes)  // operands come before their uses
    if (n.op != skateproof::tape_detail::Op::kVar) {
      CHECK(n.a < int(&n - tape.nodes.data()));
      CHECK(n.b < int(&n - tape.nodes.data()));
    }
}

namespace {

// The same field twice: written with repeated sub-expressions and the identities a · 1, a · 0,
// a + 0, a − 0, 0 − a, a / 1 (as AD<1, TapeVar> and the controller's formulas produce them), and
// written by hand with each sub-expression once and the identities removed.
template <bool kShared>
struct Twice {
  template <class T>
  void operator()(const T& t, const std::array<T, 3>& x, std::array<T, 3>& dx) const {
    using std::cos;
    using std::sin;
    using std::tanh;
    const T a = x[0], b = x[1], c = x[2];
    if constexpr (!kShared) {
      const T zero(0.0), one(1.0);
      dx[0] = sin(a * b) * c + sin(a * b) * (a * b) + (a * b) * one + zero * c + (c - zero);
      dx[1] = (a * b) / (1.0 + a * a) - (a * b) / (1.0 + a * a) * tanh(c) + tanh(c) / one +
              (zero - cos(a * b)) + t * (a * b);
      dx[2] = -(a * b) + (zero + c) * (a * b) - one * (c * c) + (c * c) * -1.0;
    } else {
      const T s = a * b, q = s / (1.0 + a * a), th = tanh(c), cc = c * c;
      dx[0] = sin(s) * c + sin(s) * s + s + c;
      dx[1] = q - q * th + th + -cos(s) + t * s;
      dx[2] = -s + c * s - cc + -cc;
    }
  }
};
using Repeated = Twice<false>;
using Shared = Twice<true>;

}  // namespace

TEST_CASE("tape: a repeated sub-expression and a · 1, a · 0, a + 0 are recorded once or not at all",
          "[tape]") {
  const Tape rep = skateproof::record_field<3>(Repeated{});
  const Tape sh = skateproof::record_field<3>(Shared{});
  CHECK(rep.nodes.size() == sh.nodes.size());
  // The replay is the same recurrences on the same operands: bit for bit the shared field's.
  const int K = 12;
  const std::array<Interval, 3> x{Interval(0.3, 0.31), Interval(-0.7), Interval(0.45, 0.46)};
  TaylorReplay<Interval> r1(rep), r2(sh);
  r1.run(Interval(0.2), x, K);
  r2.run(Interval(0.2), x, K);
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k <= K; ++k) {
      const Interval& u = r1.coefficients()[std::size_t(i)][std::size_t(k)];
      const Interval& v = r2.coefficients()[std::size_t(i)][std::size_t(k)];
      INFO("state " << i << ", order " << k << ": " << u << " and " << v);
      CHECK(u.lower() == v.lower());
      CHECK(u.upper() == v.upper());
    }
  // And both are the field's coefficients (Series<Interval> re-evaluating Repeated).
  const auto ref =
      skateproof::validated::solution_coefficients<3, Interval>(Repeated{}, Interval(0.2), x, K);
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k <= K; ++k)
      CHECK(overlap(r1.coefficients()[std::size_t(i)][std::size_t(k)],
                    ref[std::size_t(i)][std::size_t(k)]));
}
