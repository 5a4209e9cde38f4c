// The symmetries S and M of transverse/symmetry.hpp, on which the certifier's Appendix suprema
// rely (certify.cpp: the (μ, −) case's constants are those of (μ, +), and μ = 0 is searched on
// α1 ∈ [0, π]): each identity in double at seeded random points and parameter sets, and with
// interval enclosures at exact mirrored points (π − α1 enclosed), whose true values must agree.
#include <catch2/catch.hpp>
#include <random>

#include "skateproof/scalar/interval.hpp"
#include "skateproof/transverse/first_subsystem.hpp"
#include "skateproof/transverse/symmetry.hpp"
#include "skateproof/transverse/transverse.hpp"
#include "support/tolerances.hpp"

using namespace skateproof;
using skateproof::test::close;

namespace {

constexpr double kPi = 3.141592653589793;

struct Case {
  transverse::FcParams<double> p;
  std::array<double, 3> x;
};

// The paper's set, then random sets; both μ, points over the whole torus and η̄ ∈ [−1.5, 1.5].
std::vector<Case> cases() {
  std::vector<Case> v;
  std::mt19937_64 rng(2018);
  std::uniform_real_distribution<double> ua(0.0, 2 * kPi), ue(-1.5, 1.5), up(0.05, 2.5);
  for (int i = 0; i < 400; ++i) {
    const double mu = (i % 2) ? 1.0 : 0.0;
    const transverse::FcParams<double> p =
        i < 100 ? transverse::FcParams<double>{0.15, 2.0, 0.8, 0.64, mu}
                : transverse::FcParams<double>{ue(rng), up(rng), ue(rng), up(rng), mu};
    v.push_back({p, {ua(rng), ua(rng), ue(rng)}});
  }
  return v;
}

template <typename T>
transverse::FcParams<T> negated(const transverse::FcParams<T>& p) {  // (−ε1, ε2, −ε3, ε4, μ)
  return transverse::FcParams<T>{-p.eps1, p.eps2, -p.eps3, p.eps4, p.mu};
}

transverse::FcParams<Interval> lift(const transverse::FcParams<double>& p) {
  return {Interval(p.eps1), Interval(p.eps2), Interval(p.eps3), Interval(p.eps4), Interval(p.mu)};
}

transverse::TransverseValue<double> tv_at(const transverse::FcParams<double>& p,
                                          const std::array<double, 3>& x) {
  return transverse_value(p, x[0], x[1], x[2]);
}

// The identities of symmetry.hpp between v = value at x and m = value at the mirrored point:
// f_g(m) = diag(−1, −1, 1) f_g(x), x4*(m) = −x4*(x), ∂f_g/∂η̄(m) = diag(1, 1, −1) ∂f_g/∂η̄(x),
// H̄_g(m) = diag(1, 1, −1) H̄_g(x) diag(1, c2, c3). `agree(a, b)` compares one entry.
template <typename T, typename Agree>
void check_identities(const transverse::TransverseValue<T>& v,
                      const transverse::TransverseValue<T>& m, double c2, double c3,
                      const Agree& agree) {
  const double fs[3] = {-1, -1, 1}, es[3] = {1, 1, -1}, cs[3] = {1, c2, c3};
  for (int i = 0; i < 3; ++i) {
    agree(m.f_g(i), T(fs[i] * v.f_g(i)));
    agree(m.df_g_deta(i), T(es[i] * v.df_g_deta(i)));
  }
  agree(m.x4_star, T(-v.x4_star));
  const Mat3<T> hv = H_g_bar(v), hm = H_g_bar(m);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) agree(hm(i, j), T(es[i] * cs[j] * hv(i, j)));
}

// Interval version: the enclosures of two equal true values intersect; each must be narrow
// (< 1e-9), or intersection would prove nothing.
auto interval_agree = [](const Interval& a, const Interval& b) {
  CHECK(width(a) < 1e-9);
  CHECK(width(b) < 1e-9);
  CHECK(a.lower() <= b.upper());
  CHECK(b.lower() <= a.upper());
};

}  // namespace

TEST_CASE("S maps case (mu, -) onto case (mu, +) with orthogonal signs", "[transverse]") {
  for (const auto& c : cases()) {
    const auto v = tv_at(negated(c.p), c.x);
    const auto m = tv_at(c.p, transverse::sign_mirror(c.x));
    check_identities(v, m, 1, -1, [](double a, double b) { CHECK(close(a, b)); });
    // Closed forms: det H̄_g and its numerator N are equal at the two points (det D = 1).
    const auto sx = transverse::sign_mirror(c.x);
    CHECK(close(det_H_g_bar_closed(c.p, sx[0], sx[1], sx[2]),
                det_H_g_bar_closed(negated(c.p), c.x[0], c.x[1], c.x[2])));
    CHECK(close(det_H_g_bar_numerator(c.p, sx[0], sx[1]),
                det_H_g_bar_numerator(negated(c.p), c.x[0], c.x[1])));
  }
}

TEST_CASE("M maps case (0, s) onto itself; it does not hold for mu = 1", "[transverse]") {
  int mu1_broken = 0, mu1 = 0;
  for (const auto& c : cases()) {
    const auto v = tv_at(c.p, c.x);
    const auto m = tv_at(c.p, transverse::mu0_mirror(c.x));
    if (c.p.mu == 0) {
      check_identities(v, m, -1, 1, [](double a, double b) { CHECK(close(a, b)); });
    } else {
      // The μ(ε1 + ε3) term of f_c1 breaks M: f_g1(Mx) = −f_g1(x) + 2μ(ε1 + ε3).
      ++mu1;
      if (!close(m.f_g(0), -v.f_g(0), 1e-6, 1e-6)) ++mu1_broken;
    }
  }
  CHECK(mu1 == 200);
  CHECK(mu1_broken == mu1);
}

TEST_CASE("S and M hold for interval enclosures at exactly mirrored points", "[transverse]") {
  const Interval pi = interval_pi();
  for (const auto& c : cases()) {
    const Interval a1(c.x[0]), a2(c.x[1]), eta(c.x[2]);
    const auto v_minus = transverse_value(lift(negated(c.p)), a1, a2, eta);
    // S: (π − α1, α2, −η̄), with π enclosed: the true values at the exact point lie inside.
    const auto s = transverse_value(lift(c.p), Interval(pi - a1), a2, Interval(-eta));
    check_identities(v_minus, s, 1, -1, interval_agree);
    if (c.p.mu == 0) {
      const auto v = transverse_value(lift(c.p), a1, a2, eta);
      const auto m = transverse_value(lift(c.p), Interval(pi + a1), Interval(-a2), Interval(-eta));
      check_identities(v, m, -1, 1, interval_agree);
    }
  }
}
