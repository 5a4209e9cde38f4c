#pragma once
/// The checker's transcription of the raw 3×3 determinant det H̄_g (18)–(19) with
/// f = Ψ(f_c(α), η̄) (35)–(37), evaluated in Arb ball arithmetic. Independent of
/// src/transverse by design (DESIGN.md). verify.cpp bounds boxes through the closed form
/// (det_closed.hpp); this transcription cross-checks it in tests/checker (det_closed_test).
#include <array>
#include <cstddef>

namespace skateproof::checker {

/// One case of the claim: ε1..ε4 as recorded, μ, and the sign applied to (ε1, ε3).
struct CaseParams {
  double eps1 = 0, eps2 = 0, eps3 = 0, eps4 = 0;
  int mu = 0;
  int eps_sign = 1;
  double eta_lo = 0, eta_hi = 0;
};

/// A box in unit coordinates u ∈ [0,1]³: α_i = 2π u_i, η̄ = lo + (hi − lo) u_3. The bounds
/// are dyadic doubles (k/2^ℓ, ℓ ≤ 52), so halving them is exact.
struct UnitBox {
  std::array<double, 3> lo{}, hi{};
};

/// A rigorous lower bound of sign·det H̄_g over a box, and which variable spreads it most.
struct BoxBound {
  double lower = 0;  // rounded down: sign·det ≥ lower on the whole box
  int widest = 0;    // the dimension whose mean-value term |∂det/∂x_i|·r_i is largest
  std::size_t evaluations = 0;
};

class DetHg {
 public:
  explicit DetHg(const CaseParams& p);
  ~DetHg();
  DetHg(const DetHg&) = delete;
  DetHg& operator=(const DetHg&) = delete;

  /// max(natural extension, mean-value form at the centre); when that is below `target`,
  /// tightened on faces where a partial derivative has a certain sign (the minimum lies there).
  BoxBound lower_bound(const UnitBox& box, int sign, double target) const;

  /// Enclosure of det H̄_g at a point (α1, α2, η̄ given exactly as doubles): [lo, hi].
  std::array<double, 2> at_point(double alpha1, double alpha2, double eta_bar) const;

  /// Enclosure of det H̄_g at the exact point of unit coordinates u (α_i = 2π u_i, ...).
  std::array<double, 2> at_unit_point(const std::array<double, 3>& u) const;

 private:
  struct Impl;
  Impl* impl_;
};

/// Confirms sign·det ≥ bound on the box, bisecting up to max_depth times where the first
/// enclosure is too weak (each accepted sub-box is itself a proof), giving up once
/// `evaluations` (which it increments) reaches max_evaluations. `best` receives the
/// smallest lower bound met (for the report).
bool confirm_bound(const DetHg& det, const UnitBox& box, int sign, double bound, int max_depth,
                   std::size_t max_evaluations, std::size_t& evaluations, double& best);

}  // namespace skateproof::checker
