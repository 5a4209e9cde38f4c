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

/// Central differences (f(x + h) − f(x − h)) / 2h against autodiff (formula_harness.hpp): the
/// error is h² |f‴| / 6 from truncation plus about ε |f| / h from rounding (ε = 2.2e-16),
/// smallest at h = ε^{1/3} ≈ 6e-6, where both are ≈ 4e-11 times the size of f and its third
/// derivative. Those stay below ~1e3 at the harness's points (ε up to 2.5, |η̄| ≤ 1.5, the
/// (1 + w²)^{-5/2} of ∂Ψ), so the error is below 4e-8; 1e-6 leaves a factor 25 and still fails
/// on a wrong coefficient or sign, which moves a derivative by 1e-2 or more.
inline constexpr double kCentralDiffStep = 6e-6;
inline constexpr double kCentralDiffRel = 1e-6;
inline constexpr double kCentralDiffAbs = 1e-6;

/// Width of an interval enclosure at a point (a box of width 0): only rounding widens it, one
/// ulp (2.2e-16 relative) per operation at most, on terms of size ≤ ~1e2 in a few dozen
/// operations, with cancellation; 1e-10 relative (and absolute, for values near 0) is 1e6
/// ulps, and a formula that is not evaluated as a point (a dependency on a wide constant, a
/// wrong branch of sin) gives width ≥ 1e-3.
inline constexpr double kPointWidthRel = 1e-10;
inline constexpr double kPointWidthAbs = 1e-10;

/// Convergence of the natural interval extension on the boxes x ± r (formula_harness.hpp): its
/// width is c·r + O(r²) (first order, c ≥ the sum of the |partial derivatives|), so halving r
/// halves the width up to the O(r) relative term, below 0.1 for r ≤ kBoxRadius at the
/// harness's points (second derivatives ≤ ~1e2 times the first); where c = 0 the width is
/// O(r²) and falls by 4. The check is w(r/2) ≤ 0.6 w(r) + w(0), over kHalvings radii.
inline constexpr double kHalvingRatio = 0.6;
inline constexpr double kBoxRadius = 1e-3;
inline constexpr int kHalvings = 8;
inline constexpr int kBoxSamples = 8;  // seeded samples per box, besides its corners

}  // namespace skateproof::test
