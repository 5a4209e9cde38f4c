// Group axioms for SE(2) (1) and the chained group ⋆ (Sec. IV.C), on special and seeded
// random elements; double and autodiff scalars.
#include <catch2/catch.hpp>
#include <Eigen/LU>
#include <bit>
#include <cstdint>
#include <random>

#include "skateproof/lie/chained.hpp"
#include "skateproof/lie/se2.hpp"
#include "skateproof/scalar/autodiff.hpp"
#include "support/tolerances.hpp"

using namespace skateproof;
using namespace skateproof::lie;  // the layer under test
using skateproof::test::close;

namespace {

double val(double x) { return x; }
template <typename D>
double val(const Eigen::AutoDiffScalar<D>& x) {
  return x.value();
}

template <typename T>
bool vec_close(const Vec3<T>& a, const Vec3<T>& b) {
  for (int i = 0; i < 3; ++i)
    if (!close(val(a(i)), val(b(i)))) return false;
  return true;
}

template <typename T>
std::vector<Vec3<T>> samples() {
  std::mt19937_64 rng(20181);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  const double pi = 3.141592653589793;
  std::vector<Vec3<T>> s = {Vec3<T>(T(0), T(0), T(0)), Vec3<T>(T(1), T(-1), T(pi / 2)),
                            Vec3<T>(T(0), T(2), T(pi)), Vec3<T>(T(-1), T(0.5), T(-pi / 2))};
  for (int i = 0; i < 50; ++i) s.emplace_back(T(u(rng)), T(u(rng)), T(u(rng)));
  return s;
}

}  // namespace

TEMPLATE_TEST_CASE("SE(2) group axioms (1)", "[lie]", double, (AD<2, double>)) {
  using T = TestType;
  const auto s = samples<T>();
  const Vec3<T> e = se2_identity<T>();
  for (size_t i = 0; i < s.size(); ++i) {
    const Vec3<T>& a = s[i];
    const Vec3<T>& b = s[(i + 7) % s.size()];
    const Vec3<T>& c = s[(i + 13) % s.size()];
    CHECK(vec_close<T>(se2_compose(a, e), a));
    CHECK(vec_close<T>(se2_compose(e, a), a));
    CHECK(vec_close<T>(se2_compose(a, se2_inverse(a)), e));
    CHECK(vec_close<T>(se2_compose(se2_inverse(a), a), e));
    CHECK(vec_close<T>(se2_compose(se2_compose(a, b), c), se2_compose(a, se2_compose(b, c))));
    // (a • b)⁻¹ = b⁻¹ • a⁻¹
    CHECK(
        vec_close<T>(se2_inverse(se2_compose(a, b)), se2_compose(se2_inverse(b), se2_inverse(a))));
  }
}

TEST_CASE("se2_between(a, b) is bitwise se2_inverse(a) • b", "[lie]") {
  // Bitwise, value and derivatives: the controller's pose error uses it, and simulations
  // must reproduce their earlier runs.
  using A = AD<2, double>;
  std::mt19937_64 rng(20182);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  auto same = [](double x, double y) {
    return std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y);
  };
  for (int k = 0; k < 500; ++k) {
    Vec3<A> a, b;
    for (int i = 0; i < 3; ++i) {
      a(i) = A(u(rng), Eigen::Vector2d(u(rng), u(rng)));
      b(i) = A(u(rng), Eigen::Vector2d(u(rng), u(rng)));
    }
    const Vec3<A> got = se2_between(a, b), want = se2_compose(se2_inverse(a), b);
    Vec3<double> ad, bd;
    for (int i = 0; i < 3; ++i) {
      ad(i) = a(i).value();
      bd(i) = b(i).value();
    }
    const Vec3<double> got_d = se2_between(ad, bd), want_d = se2_compose(se2_inverse(ad), bd);
    for (int i = 0; i < 3; ++i) {
      CHECK(same(got(i).value(), want(i).value()));
      CHECK(same(got(i).derivatives()(0), want(i).derivatives()(0)));
      CHECK(same(got(i).derivatives()(1), want(i).derivatives()(1)));
      CHECK(same(got_d(i), want_d(i)));
    }
  }
}

TEST_CASE("SE(2) product is the composition of rigid motions", "[lie]") {
  // a • b acts on a point p as a(b(p)), with g(p) = R(g3) p + g_{1,2}: checks (1) against
  // the geometric meaning rather than against itself.
  const auto s = samples<double>();
  const Vec2<double> p(0.3, -1.7);
  auto act = [](const Vec3<double>& g, const Vec2<double>& q) -> Vec2<double> {
    return rot(g(2)) * q + g.head<2>();
  };
  for (size_t i = 0; i + 1 < s.size(); ++i) {
    const Vec2<double> lhs = act(se2_compose(s[i], s[i + 1]), p);
    const Vec2<double> rhs = act(s[i], act(s[i + 1], p));
    CHECK(close(lhs(0), rhs(0)));
    CHECK(close(lhs(1), rhs(1)));
  }
}

TEST_CASE("R(θ) and R̄(θ) are rotations", "[lie]") {
  for (const auto& g : samples<double>()) {
    const Mat2<double> r = rot(g(2));
    const Mat2<double> rtr = r.transpose() * r;
    CHECK(close(rtr(0, 0), 1.0));
    CHECK(close(rtr(0, 1) + 1.0, 1.0));
    CHECK(close(r.determinant(), 1.0));
    const Mat3<double> rb = rot_bar(g(2));
    CHECK(rb(2, 2) == 1.0);
    CHECK(rb(0, 2) == 0.0);
    CHECK(rb(2, 0) == 0.0);
  }
}

TEMPLATE_TEST_CASE("chained group ⋆ axioms (Sec. IV.C)", "[lie]", double, (AD<2, double>)) {
  using T = TestType;
  const auto s = samples<T>();
  const Vec3<T> e = chained_identity<T>();
  for (size_t i = 0; i < s.size(); ++i) {
    const Vec3<T>& a = s[i];
    const Vec3<T>& b = s[(i + 5) % s.size()];
    const Vec3<T>& c = s[(i + 11) % s.size()];
    CHECK(vec_close<T>(chained_compose(a, e), a));
    CHECK(vec_close<T>(chained_compose(e, a), a));
    CHECK(vec_close<T>(chained_compose(a, chained_inverse(a)), e));
    CHECK(vec_close<T>(chained_compose(chained_inverse(a), a), e));
    CHECK(vec_close<T>(chained_compose(chained_compose(a, b), c),
                       chained_compose(a, chained_compose(b, c))));
  }
}

TEST_CASE("chained system (25) is left-invariant under ⋆", "[lie]") {
  // For ẋ = (u1, x1 u2, u2) (the first three equations of (25) in (x4, x5, x6)), the
  // left-translate y = a ⋆ x obeys the same equations with the same inputs.
  const auto s = samples<double>();
  for (size_t i = 0; i + 1 < s.size(); ++i) {
    const Vec3<double>& a = s[i];
    const Vec3<double>& x = s[i + 1];
    const double u1 = 0.7, u2 = -1.3;
    AD<1, double> t = ad_variable<1, double>(0.0, 0);
    Vec3<AD<1, double>> xt(x(0) + t * u1, x(1) + t * (x(0) * u2), x(2) + t * u2);
    Vec3<AD<1, double>> at(AD<1, double>(a(0)), AD<1, double>(a(1)), AD<1, double>(a(2)));
    const Vec3<AD<1, double>> y = chained_compose(at, xt);
    CHECK(close(y(0).derivatives()(0), u1));
    CHECK(close(y(1).derivatives()(0), y(0).value() * u2));
    CHECK(close(y(2).derivatives()(0), u2));
  }
}
