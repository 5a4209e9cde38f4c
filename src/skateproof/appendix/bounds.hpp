#pragma once
/// `bounds`: the Appendix of Morin & Samson 2018 made computable (issue 7, part 1).
/// Derivation, with the corrections to (42), (50) and ε̄_h: proofs/appendix-bounds.md.
/// Every step is interval arithmetic (skateproof::Interval); the inputs are proven upper
/// bounds (from `certify`) and the stated reference class, and every formula is monotone in
/// them, so the reported side of each enclosure is a proven bound.
#include <array>
#include <string>

#include <nlohmann/json.hpp>

#include "skateproof/scalar/interval.hpp"

namespace skateproof::bounds {

using Mat3 = std::array<std::array<double, 3>, 3>;

/// Proven suprema from `certify` over all cases (μ, sign) and the domain of η̄.
struct CertifiedConstants {
  double eps_f = 0;          // ≥ max(sup|f_g|, sup|x4*|)
  double f_g_sup = 0;        // ≥ sup|f_g|
  double eps_h = 0;          // ≥ max_β |h(β)|
  double inv_Hg_norm = 0;    // ≥ sup ‖H̄_g⁻¹‖₂
  double dfg_deta_norm = 0;  // ≥ sup ‖∂f_g/∂η̄‖₂
  double eta_lo = 0, eta_hi = 0;  // the certified domain of η̄
};

/// The stated reference class (an assumption of the bound, not checked by the tool).
struct ReferenceClass {
  double u_r_max = 0;          // sup_t |u_r(t)|
  double u_r3_max = 0;         // sup_t |u_r3(t)| (≤ u_r_max; defaults to it)
  double eta_bar_max = 0;      // sup_t |η̄(t)|, must lie in the certified domain
  double eta_bar_dot_max = 0;  // sup_t |η̄̇(t)|
};

/// Step-1 control (22) or (24) and its gains.
struct Gains {
  int step1 = 24;
  Mat3 K_g{};
  Mat3 W_g{};  // (24) only
};

struct BoundsInput {
  std::string source, description;
  ReferenceClass reference;
  Gains gains;
};

/// Loads a bounds file (data/bounds/*.toml); throws InputError (`FILE: KEY: problem`).
BoundsInput load_bounds_input(const std::string& path);

struct BoundsResult {
  Interval eps_f, eps_h;
  Interval lambda_min;   // lower end: λ_min((K_g + K_gᵀ)/2) (Gershgorin)
  Interval K_norm;       // upper end: ‖K_g‖₂ ≤ sqrt(‖K_g‖₁‖K_g‖∞)
  Interval rho_W;        // upper end: sqrt((W_g⁻¹)₁₁ λ_max(W_g)), the (24) factor; 1 for (22)
  Interval B_inv;        // upper end: sup ‖B_g⁻¹‖ ≤ sup‖H̄_g⁻¹‖ (1 + ε_f)
  Interval c1, c0;       // |x5*| ≤ c1 |z_g| + c0 for the chosen step-1 control
  Interval c_22, c_24;   // c = max(c1, c0) for (22) and for (24)
  Interval c;            // the one used (step1)
  Interval eps_h_bar;    // lower end: λ_min/(c(1+ε_f))
  Interval factor;       // ε̄_h/ε_h (lower end)
  bool proven = false;   // ε_h < ε̄_h certainly
  Interval limsup_x4, limsup_x5;  // (49), upper ends
  Interval limsup_z_g;   // after (50) (corrected), upper end; meaningful only when proven
  Interval limsup_g, limsup_g_fg;  // |g̃| ≤ |z_g| + ε_f, and with sup|f_g| in place of ε_f
};

/// Throws InputError (key reference_class.eta_bar_max) when the class leaves the domain, and
/// (key control.K_g / control.W_g) when the gains are not usable (λ_min ≤ 0, W not SPD).
BoundsResult compute(const CertifiedConstants& k, const BoundsInput& in);

nlohmann::json to_json(const BoundsResult& r, const CertifiedConstants& k, const BoundsInput& in);

}  // namespace skateproof::bounds
