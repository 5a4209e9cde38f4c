#pragma once
/// The checker's re-verification of the coupling coefficient κ of controller (24)
/// (proofs/appendix-bounds.md §4): for symmetric positive-definite W_g,
///   κ(α, η̄) = ( sqrt((W_g⁻¹)₁₁ · cᵀ W_g c) + |c1| ) / 2,   c = H̄_g⁻¹ e3,
/// with c = (A d^{3/2}, B d, C d)/N(α), d = 1 + w², w = f_c3 + η̄ f_c1 (35)–(37), where
/// a = ∂f_c1/∂α, b = ∂f_c4/∂α, A = a1 b2 − a2 b1, B = b2 − a2 f_c3, C = a1 f_c3 − b1 are
/// functions of α alone (the cofactors of H̄_g's first two rows (18)–(19); N the numerator
/// of the closed form of det H̄_g, Coq Nc). When W11 (W⁻¹)11 ≤ 25, κ(α, ·) is nondecreasing
/// in d, which is convex in η̄, so its maximum over an η̄ range is at an end (§4, "η̄ at the
/// ends"): a claim κ ≤ bound on α box × [η_lo, η_hi] is confirmed on the two end faces.
/// Transcribed here from (37) and that derivation, not from src/skateproof/appendix; Arb.
#include <array>
#include <cstddef>

#include "skateproof/checker/det_closed.hpp"
#include "skateproof/checker/det_hg.hpp"

namespace skateproof::checker {

/// W_g as its upper triangle: w11 w12 w13 w22 w23 w33.
using SymMat3 = std::array<double, 6>;

class Kappa {
 public:
  /// `p`: the case (its η̄ range is the record's); `det_sign`, `L`: the case's verified
  /// sign and lower bound of |det H̄_g| (so sign·N ≥ L on every box).
  Kappa(const CaseParams& p, const SymMat3& W, int det_sign, double L);
  ~Kappa();
  Kappa(const Kappa&) = delete;
  Kappa& operator=(const Kappa&) = delete;

  /// W_g positive definite (leading minors > 0) and W11 (W⁻¹)11 ≤ 25, both proven in Arb:
  /// the end reduction holds. Nothing else may be confirmed otherwise.
  bool end_reduction_valid() const;

  /// Enclosure of κ at α = 2π(u1, u2), η̄ at the end e (0: lo, 1: hi).
  std::array<double, 2> at_unit_point(double u1, double u2, int e) const;

  /// Confirms κ ≤ bound on the α box of `box` (its η̄ part is ignored: the whole range),
  /// bisecting in α up to max_depth times and max_evaluations end evaluations; refuted when
  /// a point value exceeds the bound.
  Confirmation confirm(const UnitBox& box, double bound, int max_depth,
                       std::size_t max_evaluations) const;

  struct Impl;

 private:
  Impl* impl_;
};

}  // namespace skateproof::checker
