#pragma once
/// The checker's own transcription of the Appendix's small-gain step (proofs/appendix-bounds.md
/// §6–§8) for controllers (24) and (22), from re-verified suprema: the regime verdict κ|ε5| < 1, ε̄5
/// and the limsups of |x̃4|, |x̃5|, |z_g| and |g̃|. Arb; every result rounded outward. Written from
/// the derivation, not from src/skateproof/appendix.
#include <array>

namespace skateproof::checker {

/// Re-verified upper bounds of the suprema over the question's class and every case.
/// kappa: κ of the question's controller ((24) or κ22); q0, beta1, beta0 for (24), rho22 for
/// (22).
struct SupremaUpper {
  double kappa = 0, sigma1 = 0, f12 = 0, x4_star = 0, f_g = 0, q0 = 0, beta1 = 0, beta0 = 0;
  double rho22 = 0;
};

struct Limsups {
  bool proven = false;          // κ|ε5| < 1 proven
  double kappa_eps5_upper = 0;  // κ|ε5| ≤ this
  double eps5_bar_lower = 0;    // 1/κ ≥ this: κ|ε5| < 1 for every |ε5| below it
  double lambda_lower = 0;      // λ_min((K_g + K_gᵀ)/2) ≥ this (Gershgorin)
  double x5_sup = 0;            // X5 = sup_β |(ε5ε6/4) sin 2β| + X|ε6 cos β| ≤ this
  // Upper bounds; z_g and g̃ only when proven.
  double x4 = 0, x5 = 0, z_g = 0, g = 0;
  double a = 0, b1 = 0, b0 = 0;  // §8: a lower, b1 and b0 upper
};

/// §8 with X4 = |ε5|, X5 = x5_sup:  a = λ(1 − κX4),  σ3 = √(1 + |f_12|²),
///   (24): b1 = X5(σ1 + X4σ3) + X4(κ q0 + (√ε_g/2) β1),  b0 = X4 (√ε_g/2) β0;
///   (22) (§7: x5*'s z-linear part is in κ22, its z-free part gives ρ22; ε_g unused):
///         b1 = X5(σ1 + X4σ3) + X4 ρ22,  b0 = 0;
/// limsup |z_g| ≤ B = (b1 + √(b1² + 4ab0))/(2a),  limsup |g̃| ≤ B + sup|f_g|.
Limsups appendix_limsups(int step1, const SupremaUpper& s, double eps5, double eps6, double eps_g,
                         const std::array<double, 9>& K_g);

}  // namespace skateproof::checker
