#pragma once
/// The exact transversality region of (35)–(37) (Theorem transverse_iff_region,
/// proofs/theorems/Region.v): for nonzero ε1..ε4, every μ and every η̄,
///   det H̄_g(α, η̄) ≠ 0 for all α ∈ T²  ⟺  region(x, z),  x = ε3/ε1,  z = ε4/(ε1ε2),
/// in the square-root-free form of Lemma region_poly:
///   |x| > 4/3  ∧  (x² ≤ 16z²  ∨  16z² + x² < 6x²|z|).
/// The region depends on ε only through |x| and |z|, so it is the same for both signs of
/// (ε1, ε3) (condition (39)'s sign switch) and for every μ.
#include <array>
#include <cmath>

#include "skateproof/scalar/interval.hpp"

namespace skateproof::certify {

/// The three polynomials of region_poly (squares by sqr: tight when an ε straddles 0), cleared of
/// denominators so that no division by an ε is needed (an interval ε1 straddling 0 would otherwise
/// give the whole line):
///   g[0] = 9ε3² − 16ε1²                        (> 0  ⟺  |x| > 4/3; times 9ε1²),
///   g[1] = 16ε4² − ε2²ε3²                      (≥ 0  ⟺  x² ≤ 16z²; times ε1²ε2²),
///   g[2] = 6ε3²|ε2||ε4| − |ε1|(16ε4² + ε2²ε3²)  (> 0  ⟺  16z² + x² < 6x²|z|; times |ε1|³ε2²);
/// so for nonzero ε1, ε2: region  ⟺  g[0] > 0 ∧ (g[1] ≥ 0 ∨ g[2] > 0).
template <typename T>
std::array<T, 3> region_polynomials(const T& e1, const T& e2, const T& e3, const T& e4) {
  using std::abs;
  const T e1s = sqr(e1), e2s = sqr(e2), e3s = sqr(e3), e4s = sqr(e4);
  return {T(T(9) * e3s - T(16) * e1s), T(T(16) * e4s - e2s * e3s),
          T(T(6) * e3s * abs(e2) * abs(e4) - abs(e1) * T(T(16) * e4s + e2s * e3s))};
}

/// region_poly in double arithmetic: rounded, so a reference for tests and plots, never a proof.
inline bool in_region_double(double e1, double e2, double e3, double e4) {
  const auto g = region_polynomials(e1, e2, e3, e4);
  return g[0] > 0 && (g[1] >= 0 || g[2] > 0);
}

enum class RegionVerdict { kTransverse, kNotTransverse, kUndecided };

/// Theorem transverse_iff_region decided for every ε in the box e[0..3] (point intervals for
/// one parameter set): kTransverse when every ε of the box is in the region, kNotTransverse
/// when none is, kUndecided when the interval evaluation is not decisive (the box meets the
/// boundary, or comes within a few ulps of it) or when some εi may be 0 (the theorem's
/// hypotheses). Sound: each answer is a consequence of the theorem for every ε of the box.
inline RegionVerdict region_verdict(const std::array<Interval, 4>& e) {
  for (const Interval& v : e)
    if (!(cergt(v, 0.0) || cerlt(v, 0.0))) return RegionVerdict::kUndecided;
  const auto g = region_polynomials(e[0], e[1], e[2], e[3]);
  if (cergt(g[0], 0.0) && (cerge(g[1], 0.0) || cergt(g[2], 0.0))) return RegionVerdict::kTransverse;
  if (cerle(g[0], 0.0) || (cerlt(g[1], 0.0) && cerle(g[2], 0.0)))
    return RegionVerdict::kNotTransverse;
  return RegionVerdict::kUndecided;
}

/// One parameter set (ε1..ε4 as doubles, taken as exact).
inline RegionVerdict region_verdict(double e1, double e2, double e3, double e4) {
  return region_verdict({Interval(e1), Interval(e2), Interval(e3), Interval(e4)});
}

/// What the output cites.
inline constexpr const char* kRegionTheorem =
    "Theorem transverse_iff_region (proofs/theorems/Region.v)";

}  // namespace skateproof::certify
