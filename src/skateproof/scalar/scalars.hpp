#pragma once
/// The supported scalars, listed once (after Drake's default_scalars.h): double (controller,
/// simulation), autodiff over double (exact derivatives), Interval and autodiff over Interval
/// (certifier, mean-value forms).
#include "skateproof/scalar/autodiff.hpp"
#include "skateproof/scalar/interval.hpp"
#include "skateproof/scalar/interval_eigen.hpp"

namespace skateproof {
using ADd1 = AD<1, double>;
using ADd3 = AD<3, double>;
using ADi3 = AD<3, Interval>;

/// max(x, lo) for a quantity known to be ≥ lo everywhere (|N(α)| ≥ L, L the certified lower
/// bound of |det H̄_g|): for an interval, its intersection with [lo, ∞), which is sound
/// because the true value lies there; for autodiff, the value is raised and the derivative
/// kept (the function itself is unchanged, so its derivative enclosure stays valid).
inline double floor_at(double x, double lo) { return x < lo ? lo : x; }
inline Interval floor_at(const Interval& x, double lo) {
  return Interval(x.lower() < lo ? lo : x.lower(), x.upper() < lo ? lo : x.upper());
}
template <typename Der>
Eigen::AutoDiffScalar<Der> floor_at(const Eigen::AutoDiffScalar<Der>& x, double lo) {
  return Eigen::AutoDiffScalar<Der>(floor_at(x.value(), lo), x.derivatives());
}
}  // namespace skateproof

#define SKATEPROOF_FOR_EACH_SCALAR(X) \
  X(double)                           \
  X(::skateproof::ADd1)               \
  X(::skateproof::ADd3)               \
  X(::skateproof::Interval)           \
  X(::skateproof::ADi3)
