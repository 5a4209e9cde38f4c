#pragma once
/// SE(2) as used by the paper (Sec. II): elements g = (x, y, θ) ∈ R² × S¹, templated on the
/// scalar. Angles are not wrapped: the formulas are smooth in θ and wrapping would need a
/// branch on T.
#include <Eigen/Core>

#include "skateproof/scalar/autodiff.hpp"
#include "skateproof/scalar/matrix.hpp"

namespace skateproof::lie {

/// R(θ) of (3).
template <typename T>
Mat2<T> rot(const T& theta) {
  const SinCos<T> t = sin_cos(theta);
  const T &c = t.c, &s = t.s;
  Mat2<T> r;
  r << c, -s, s, c;
  return r;
}

/// R̄(θ) = diag(R(θ), 1) of (3).
template <typename T>
Mat3<T> rot_bar(const T& theta) {
  Mat3<T> r = identity3<T>();
  r.template topLeftCorner<2, 2>() = rot(theta);
  return r;
}

/// The group product (1): a • b = (a_{1,2} + R(a3) b_{1,2}, a3 + b3).
template <typename T>
Vec3<T> se2_compose(const Vec3<T>& a, const Vec3<T>& b) {
  Vec3<T> r;
  r.template head<2>() = a.template head<2>() + rot(a(2)) * b.template head<2>();
  r(2) = a(2) + b(2);
  return r;
}

/// Inverse in (1): g⁻¹ = (−R(−g3) g_{1,2}, −g3).
template <typename T>
Vec3<T> se2_inverse(const Vec3<T>& g) {
  Vec3<T> r;
  r.template head<2>() = -(rot(T(-g(2))) * g.template head<2>());
  r(2) = -g(2);
  return r;
}

/// a⁻¹ • b, bitwise se2_compose(se2_inverse(a), b) with R(−a3) formed once instead of twice
/// (the controller's pose error g̃ = g_r⁻¹ • g, in every evaluation).
template <typename T>
Vec3<T> se2_between(const Vec3<T>& a, const Vec3<T>& b) {
  const Mat2<T> r = rot(T(-a(2)));
  const Vec2<T> a_inv = -(r * a.template head<2>());  // se2_inverse(a), first two entries
  Vec3<T> out;
  out.template head<2>() = a_inv + r * b.template head<2>();
  out(2) = T(-a(2)) + b(2);
  return out;
}

/// The neutral element e = (0, 0, 0).
template <typename T>
Vec3<T> se2_identity() {
  return Vec3<T>::Constant(lit<T>(0));
}

}  // namespace skateproof::lie
