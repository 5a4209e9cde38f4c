#pragma once
/// Sec. IV.C, control of the second subsystem (25): ξ (27), p_ξ (29), z_ξ (30),
/// A_ξ, H_ξ, B_ξ, q_ξ (31). Templated on the scalar.
#include "skateproof/lie/chained.hpp"
#include "skateproof/transverse/transverse.hpp"

namespace skateproof::transverse {

/// Eq. (27): ξ = x*⁻¹ ⋆ x with x = (x4, x5, x6), x* = (x4*, x5*, x6*).
template <typename T>
Vec3<T> xi(const Vec3<T>& x456, const Vec3<T>& x456_star) {
  return lie::chained_compose(lie::chained_inverse(x456_star), x456);
}

/// Eq. (29): p_ξ = (−ẋ4*, −ẋ5* + x4* ẋ6* − ẋ4* ξ3, −ẋ6*).
template <typename T>
Vec3<T> p_xi(const Vec3<T>& xi_v, const T& x4_star, const Vec3<T>& x456_star_dot) {
  return Vec3<T>(-x456_star_dot(0),
                 -x456_star_dot(1) + x4_star * x456_star_dot(2) - x456_star_dot(0) * xi_v(2),
                 -x456_star_dot(2));
}

/// Eq. (30): z_ξ = ξ ⋆ h⁻¹.
template <typename T>
Vec3<T> z_xi(const Vec3<T>& xi_v, const Vec3<T>& h) {
  return lie::chained_compose(xi_v, lie::chained_inverse(h));
}

/// Eq. (31): A_ξ = [[1,0,0],[−h3, 1, z_ξ1],[0,0,1]].
template <typename T>
Mat3<T> A_xi(const Vec3<T>& zxi, const Vec3<T>& h) {
  Mat3<T> a = identity3<T>();
  a(1, 0) = -h(2);
  a(1, 2) = zxi(0);
  return a;
}

/// Eq. (31), rebuilt from (28) and (30) because the OCR garbles it:
/// H_ξ = [[1, 0, −h1'], [0, h1, −h2'], [0, 1, −h3']], so det H_ξ = h2' − h1 h3' = ε5ε6/2 for
/// (39). Confirmed by differentiating z_ξ along random motions
/// (tests/transverse/first_subsystem_test.cpp, "(28) and (31)").
template <typename T>
Mat3<T> H_xi(const Vec3<T>& h, const Vec3<T>& dh) {
  Mat3<T> m = Mat3<T>::Constant(lit<T>(0));
  m(0, 0) = lit<T>(1);
  m(0, 2) = -dh(0);
  m(1, 1) = h(0);
  m(1, 2) = -dh(1);
  m(2, 1) = lit<T>(1);
  m(2, 2) = -dh(2);
  return m;
}

/// Eq. (31): B_ξ = A_ξ H_ξ.
template <typename T>
Mat3<T> B_xi(const Vec3<T>& zxi, const Vec3<T>& h, const Vec3<T>& dh) {
  return A_xi(zxi, h) * H_xi(h, dh);
}

/// Eq. (31): q_ξ = [[1,0,0],[−h3,1,0],[0,0,1]] p_ξ.
template <typename T>
Vec3<T> q_xi(const Vec3<T>& pxi, const Vec3<T>& h) {
  return Vec3<T>(pxi(0), -h(2) * pxi(0) + pxi(1), pxi(2));
}

/// (27)–(31) for one scalar T, as `PREFIX template` declarations: explicit instantiation
/// declarations (PREFIX extern) below for the out-of-line scalars, so that users do not compile
/// them again, and definitions for every supported scalar in transverse/instantiate.cpp.
#define SKATEPROOF_SECOND_SUBSYSTEM_FORMULAS(PREFIX, T)                            \
  PREFIX template Vec3<T> xi<T>(const Vec3<T>&, const Vec3<T>&);                   \
  PREFIX template Vec3<T> p_xi<T>(const Vec3<T>&, const T&, const Vec3<T>&);       \
  PREFIX template Vec3<T> z_xi<T>(const Vec3<T>&, const Vec3<T>&);                 \
  PREFIX template Mat3<T> A_xi<T>(const Vec3<T>&, const Vec3<T>&);                 \
  PREFIX template Mat3<T> H_xi<T>(const Vec3<T>&, const Vec3<T>&);                 \
  PREFIX template Mat3<T> B_xi<T>(const Vec3<T>&, const Vec3<T>&, const Vec3<T>&); \
  PREFIX template Vec3<T> q_xi<T>(const Vec3<T>&, const Vec3<T>&);

#define SKATEPROOF_X(T) SKATEPROOF_SECOND_SUBSYSTEM_FORMULAS(extern, T)
SKATEPROOF_FOR_EACH_OUT_OF_LINE_SCALAR(SKATEPROOF_X)
#undef SKATEPROOF_X

}  // namespace skateproof::transverse
