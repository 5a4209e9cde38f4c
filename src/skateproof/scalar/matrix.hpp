#pragma once
/// Fixed-size Eigen vectors and matrices on any scalar T, the vocabulary of every formula layer
/// (lie, transverse, control, appendix), and the identity built for every scalar.
#include <Eigen/Core>

#include "skateproof/scalar/autodiff.hpp"

namespace skateproof {

template <typename T>
using Vec2 = Eigen::Matrix<T, 2, 1>;
template <typename T>
using Vec3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Mat2 = Eigen::Matrix<T, 2, 2>;
template <typename T>
using Mat3 = Eigen::Matrix<T, 3, 3>;
template <typename T>
using Vec4 = Eigen::Matrix<T, 4, 1>;
template <typename T>
using Mat4 = Eigen::Matrix<T, 4, 4>;
template <typename T>
using Mat42 = Eigen::Matrix<T, 4, 2>;
template <typename T>
using Mat32 = Eigen::Matrix<T, 3, 2>;

/// The 3×3 identity, built from lit<T> so that every scalar (also nested autodiff, which
/// Eigen's Identity() cannot build from an int) works.
template <typename T>
Mat3<T> identity3() {
  Mat3<T> m = Mat3<T>::Constant(lit<T>(0));
  m(0, 0) = m(1, 1) = m(2, 2) = lit<T>(1);
  return m;
}

}  // namespace skateproof
