#pragma once
/// Named tolerances (STYLE.md): relative with an absolute floor, each justified once here.
#include <algorithm>
#include <cmath>

namespace skateproof::test {

/// Two evaluations of one smooth closed-form expression in double that differ only in the
/// order of a few dozen roundings (analytic vs autodiff derivative, a group identity): the
/// error is a small multiple of the unit roundoff 1.1e-16 times the magnitude of the terms
/// involved (all O(1) here), so 1e-12 leaves four orders of magnitude of slack and still fails
/// on any real mistake (a wrong coefficient changes the result at the 1e-2 level or more).
inline constexpr double kRelTol = 1e-12;
inline constexpr double kAbsFloor = 1e-12;

inline bool close(double a, double b, double rel = kRelTol, double abs_floor = kAbsFloor) {
  return std::fabs(a - b) <= std::max(abs_floor, rel * std::max(std::fabs(a), std::fabs(b)));
}

}  // namespace skateproof::test
