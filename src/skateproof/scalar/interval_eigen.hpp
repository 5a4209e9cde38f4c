// Eigen adaptor for skateproof::Interval (the Codac way): NumTraits, mixed
// Interval/double binary operations, and a tight abs2. Include this header, not Eigen's
// traits elsewhere, wherever Interval is an Eigen scalar.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <type_traits>

#include "skateproof/scalar/interval.hpp"

namespace Eigen {

/// Interval as an Eigen scalar. Real is Interval itself (no complex intervals);
/// costs reflect one directed-rounding operation per bound. Eigen algorithms that need
/// comparisons (pivoting LU/QR, norms with scaling, isApprox) do not compile for
/// Interval, by design: comparisons of intervals are deleted (see interval.hpp).
template <>
struct NumTraits<skateproof::Interval> : GenericNumTraits<skateproof::Interval> {
  using Real = skateproof::Interval;
  using NonInteger = skateproof::Interval;
  using Nested = skateproof::Interval;
  // double, not Interval: Boost's unconstrained interval(const T1&) makes every type
  // "convertible" to Interval, and Eigen promotes scalar operands of AutoDiffScalar<...
  // Interval> matrices via this Literal (a matrix operand would be taken for a scalar).
  using Literal = double;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 2,
    AddCost = 4,
    MulCost = 8
  };
  static int digits10() { return std::numeric_limits<double>::digits10; }
  static int digits() { return std::numeric_limits<double>::digits; }
  static Real epsilon() { return Real(std::numeric_limits<double>::epsilon()); }
  static Real dummy_precision() { return Real(0x1p-40); }
  static Real highest() { return Real(std::numeric_limits<double>::max()); }
  static Real lowest() { return Real(std::numeric_limits<double>::lowest()); }
  static Real infinity() { return Real(std::numeric_limits<double>::infinity()); }
};

/// Interval ⊙ double and double ⊙ Interval give Interval (Boost provides the
/// operators; the double is an exact point).
template <typename BinaryOp>
struct ScalarBinaryOpTraits<skateproof::Interval, double, BinaryOp> {
  using ReturnType = skateproof::Interval;
};
template <typename BinaryOp>
struct ScalarBinaryOpTraits<double, skateproof::Interval, BinaryOp> {
  using ReturnType = skateproof::Interval;
};

/// AutoDiffScalar over Interval (unsupported/Eigen/AutoDiff) times double, for
/// matrices of it (`0.5 * M`): with Literal = double Eigen promotes literals to double.
template <typename DerType>
class AutoDiffScalar;
template <int N, typename BinaryOp>
struct ScalarBinaryOpTraits<AutoDiffScalar<Matrix<skateproof::Interval, N, 1>>, double, BinaryOp> {
  using ReturnType = AutoDiffScalar<Matrix<skateproof::Interval, N, 1>>;
};
template <int N, typename BinaryOp>
struct ScalarBinaryOpTraits<double, AutoDiffScalar<Matrix<skateproof::Interval, N, 1>>, BinaryOp> {
  using ReturnType = AutoDiffScalar<Matrix<skateproof::Interval, N, 1>>;
};

namespace internal {

/// Boost's interval has an unconstrained template constructor interval(const T1&), so
/// std::is_convertible<X, Interval> holds for every X, and Eigen would take a matrix
/// operand of operator* for a scalar (ambiguous overloads for Matrix<Interval> *
/// Matrix<Interval>). Only arithmetic types are promoted to an Interval scalar; for
/// double the ScalarBinaryOpTraits above apply first.
template <typename T>
struct promote_scalar_arg<skateproof::Interval, T, false> {};
template <typename T>
requires std::is_arithmetic_v<T>
struct promote_scalar_arg<skateproof::Interval, T, false> {
  using type = skateproof::Interval;
};

/// numext::abs2 (used by AutoDiff's derivative rules and squaredNorm) as sqr: x·x of an
/// interval containing 0 would have a negative lower bound.
template <>
struct abs2_impl<skateproof::Interval> {
  static skateproof::Interval run(const skateproof::Interval& x) { return skateproof::sqr(x); }
};
}  // namespace internal

}  // namespace Eigen
