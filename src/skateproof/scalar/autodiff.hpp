#pragma once
/// Forward-mode autodiff glue (DESIGN.md: the third scalar). AD<N, T> carries a value and
/// N partial derivatives, each of type T (double, or Interval for mean-value forms).
#include <Eigen/Core>
#include <cmath>
#include <type_traits>
#include <unsupported/Eigen/AutoDiff>

#include "skateproof/scalar/interval.hpp"

namespace skateproof {

template <int N, typename T = double>
using AD = Eigen::AutoDiffScalar<Eigen::Matrix<T, N, 1>>;

/// A constant as a T: T(x) for double and Interval; for autodiff (also nested, for second
/// derivatives) the constant with zero derivatives, which T(x) cannot build when T's value type
/// is not constructible from double in one step. From a double, or from an enclosure (Interval):
/// an enclosure stays one for Interval and for autodiff over it; as a double (a floating-point
/// evaluation, which proves nothing) it is the enclosure's midpoint.
template <typename T>
struct Literal {
  static T make(double x) { return T(x); }
  static T make(const Interval& x) { return T(x); }
};
template <>
struct Literal<double> {
  static double make(double x) { return x; }
  static double make(const Interval& x) { return median(x); }
};
template <typename DerType>
struct Literal<Eigen::AutoDiffScalar<DerType>> {
  using Der = typename Eigen::internal::remove_all<DerType>::type;
  using Value = typename Der::Scalar;
  template <typename X>
  static Eigen::AutoDiffScalar<DerType> make(const X& x) {
    return Eigen::AutoDiffScalar<DerType>(Literal<Value>::make(x),
                                          Der::Constant(Literal<Value>::make(0.0)));
  }
};
template <typename T>
T lit(double x) {
  return Literal<T>::make(x);
}
template <typename T>
T lit(const Interval& x) {
  return Literal<T>::make(x);
}

/// sin x and cos x of one angle, for formulas that need both (R(θ) of (3), H_g of (18), f_c of
/// (37)).
template <typename T>
struct SinCos {
  T s, c;
};
template <typename T>
SinCos<T> sin_cos(const T& x) {
  using std::cos;
  using std::sin;
  return SinCos<T>{sin(x), cos(x)};
}
/// Autodiff over double: Eigen's sin and cos of an AutoDiffScalar each evaluate both sin and
/// cos of the value, so the pair cost two sincos calls (a third of the simulation's time went
/// to sincos); here one. The rules are Eigen's, (sin v, v' cos v) and (cos v, v' (−sin v)), so
/// the results are bitwise those of sin(x) and cos(x) (tests/scalar/autodiff_test.cpp).
template <typename DerType,
          std::enable_if_t<std::is_same_v<typename DerType::Scalar, double>, int> = 0>
SinCos<Eigen::AutoDiffScalar<DerType>> sin_cos(const Eigen::AutoDiffScalar<DerType>& x) {
  const double sv = std::sin(x.value()), cv = std::cos(x.value());
  return SinCos<Eigen::AutoDiffScalar<DerType>>{
      Eigen::AutoDiffScalar<DerType>(sv, x.derivatives() * cv),
      Eigen::AutoDiffScalar<DerType>(cv, x.derivatives() * (-sv))};
}

/// Seeds an independent variable: value x, derivative e_i.
template <int N, typename T>
AD<N, T> ad_variable(const T& x, int i) {
  Eigen::Matrix<T, N, 1> d = Eigen::Matrix<T, N, 1>::Constant(T(0));
  d(i) = T(1);
  return AD<N, T>(x, d);
}

/// A constant: value x, zero derivatives.
template <int N, typename T>
AD<N, T> ad_constant(const T& x) {
  return AD<N, T>(x, Eigen::Matrix<T, N, 1>::Constant(T(0)));
}

}  // namespace skateproof

namespace Eigen {

/// atan for AutoDiffScalar, which Eigen 3.4 does not provide: d atan(x) = dx / (1 + x²).
/// Found by ADL like Eigen's own sin/cos; the inner atan is found by ADL for Interval.
template <typename DerType>
inline auto atan(const AutoDiffScalar<DerType>& x) {
  using std::atan;
  using Scalar = typename internal::traits<typename internal::remove_all<DerType>::type>::Scalar;
  const Scalar v = x.value();
  return MakeAutoDiffScalar(atan(v), x.derivatives() * (Scalar(1) / (Scalar(1) + numext::abs2(v))));
}

/// x² for AutoDiffScalar: the value by numext::abs2 (for Interval: sqr, never below 0, unlike
/// x·x of an interval containing 0), the derivative 2x dx.
template <typename DerType>
inline auto sqr(const AutoDiffScalar<DerType>& x) {
  using Scalar = typename internal::traits<typename internal::remove_all<DerType>::type>::Scalar;
  return MakeAutoDiffScalar(numext::abs2(x.value()), x.derivatives() * (Scalar(2) * x.value()));
}

}  // namespace Eigen
