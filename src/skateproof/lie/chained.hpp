#pragma once
/// The group (R³, ⋆) of Sec. IV.C, on which the chained subsystem (25) is left-invariant:
/// a ⋆ b = (a1 + b1, a2 + b2 + a1 b3, a3 + b3), neutral element e = 0.
#include "skateproof/lie/se2.hpp"

namespace skateproof::lie {

/// a ⋆ b (Sec. IV.C).
template <typename T>
Vec3<T> chained_compose(const Vec3<T>& a, const Vec3<T>& b) {
  return Vec3<T>(a(0) + b(0), a(1) + b(1) + a(0) * b(2), a(2) + b(2));
}

/// a⁻¹ = (−a1, −a2 + a1 a3, −a3), so that a ⋆ a⁻¹ = a⁻¹ ⋆ a = 0.
template <typename T>
Vec3<T> chained_inverse(const Vec3<T>& a) {
  return Vec3<T>(-a(0), -a(1) + a(0) * a(2), -a(2));
}

template <typename T>
Vec3<T> chained_identity() {
  return Vec3<T>::Constant(lit<T>(0));
}

}  // namespace skateproof::lie
