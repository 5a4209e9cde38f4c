#pragma once
/// Two symmetries of (35)–(37), used by the certifier to search the Appendix suprema over
/// fewer cases and half the torus (certify.cpp). Write x = (α1, α2, η̄), D = diag(−1, −1, 1, −1)
/// and f^± for (35) with (±ε1, ε2, ±ε3, ε4, μ).
///
/// S (any μ): x ↦ (π − α1, α2, −η̄). sin(π − α1) = sin α1, cos(π − α1) = −cos α1 and
/// sin 2(π − α1) = −sin 2α1 give f_c^+(π − α1, α2) = D f_c^−(α1, α2) in (37) (the μ terms of
/// f_c1 flip with ε1, ε3). In (36), w = f_c3 + η̄ f_c1 is unchanged (both factors of η̄ f_c1
/// change sign), so f^+(S x) = D f^−(x), and by the chain rule
///   f_g^+(Sx) = diag(−1, −1, 1) f_g^−(x),   x4*^+(Sx) = −x4*^−(x),
///   ∂f_g^+/∂η̄(Sx) = diag(1, 1, −1) ∂f_g^−/∂η̄(x),
///   H̄_g^+(Sx) = diag(1, 1, −1) H̄_g^−(x) diag(1, 1, −1)   (19: column 1 (cos f3, sin f3, x4*),
///                                                         columns 2–3 −∂f_g/∂α).
/// M (μ = 0): x ↦ (π + α1, −α2, −η̄). sin(π + α1) = −sin α1, cos(π + α1) = −cos α1,
/// sin 2(π + α1) = sin 2α1 and the odd/even parts in α2 give f_c(π + α1, −α2) = D f_c(α) for
/// μ = 0 only (μ(ε1 + ε3) in f_c1 does not change sign), so within one case
///   f_g(Mx) = diag(−1, −1, 1) f_g(x),   x4*(Mx) = −x4*(x),
///   ∂f_g/∂η̄(Mx) = diag(1, 1, −1) ∂f_g/∂η̄(x),
///   H̄_g(Mx) = diag(1, 1, −1) H̄_g(x) diag(1, −1, 1).
/// The matrices are orthogonal, so |det H̄_g|, ‖H̄_g⁻¹‖₂, ‖H̄_g⁻¹‖_F, |f_g|, |x4*| and
/// ‖∂f_g/∂η̄‖ are invariant (det itself too, the signs multiply to 1). Both maps take
/// T² × [−a, a] onto itself (α mod 2π): where the η̄ range is symmetric, the suprema of these
/// quantities for (μ, −) equal those for (μ, +), and for μ = 0 the half α1 ∈ [0, π] of the
/// torus attains them (M maps α1 ∈ [π, 2π] into it). Kernel-checked for every ε, μ, α, η̄ in
/// proofs/theorems/Symmetry.v (the H̄_g and det identities, entry by entry);
/// tests/transverse/symmetry_test.cpp checks every identity above in double and with interval
/// enclosures, and that M fails for μ = 1.
#include <array>
#include <numbers>

namespace skateproof::transverse {

/// S and M above, on (α1, α2, η̄) in double (for tests and for mapping points).
inline std::array<double, 3> sign_mirror(const std::array<double, 3>& x) {
  return {std::numbers::pi - x[0], x[1], -x[2]};
}
inline std::array<double, 3> mu0_mirror(const std::array<double, 3>& x) {
  return {std::numbers::pi + x[0], -x[1], -x[2]};
}

/// Whether S and M map the η̄ range [lo, hi] onto itself.
inline bool eta_range_symmetric(double lo, double hi) { return lo == -hi; }

}  // namespace skateproof::transverse
