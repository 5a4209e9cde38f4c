#pragma once
/// Forward-mode autodiff glue (DESIGN.md: the third scalar). AD<N, T> carries a value and
/// N partial derivatives, each of type T (double, or Interval for mean-value forms).
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

namespace skateproof {

template <int N, typename T = double>
using AD = Eigen::AutoDiffScalar<Eigen::Matrix<T, N, 1>>;

/// A numeric literal as a T: T(x) for double and Interval; for autodiff (also nested, for
/// second derivatives) the literal with zero derivatives, which T(x) cannot build when T's
/// value type is not constructible from double in one step.
template <typename T>
struct Literal {
  static T make(double x) { return T(x); }
};
template <typename DerType>
struct Literal<Eigen::AutoDiffScalar<DerType>> {
  using Der = typename Eigen::internal::remove_all<DerType>::type;
  using Value = typename Der::Scalar;
  static Eigen::AutoDiffScalar<DerType> make(double x) {
    return Eigen::AutoDiffScalar<DerType>(Literal<Value>::make(x),
                                          Der::Constant(Literal<Value>::make(0.0)));
  }
};
template <typename T>
T lit(double x) {
  return Literal<T>::make(x);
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
