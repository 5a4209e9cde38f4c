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
#include <memory>

#include "skateproof/checker/det_closed.hpp"
#include "skateproof/checker/det_hg.hpp"

namespace skateproof::checker {

/// W_g as its upper triangle: w11 w12 w13 w22 w23 w33.
using SymMat3 = std::array<double, 6>;

/// A claim `quantity ≤ bound` on a box, re-verified by the checker's own transcription.
class ConstantClaim {
 public:
  virtual ~ConstantClaim() = default;
  /// Confirms the claim on `box`, bisecting up to max_depth times and max_evaluations
  /// evaluations; refuted when a point value exceeds the bound.
  virtual Confirmation confirm(const UnitBox& box, double bound, int max_depth,
                               std::size_t max_evaluations) const = 0;
};

class Kappa final : public ConstantClaim {
 public:
  /// `p`: the case (its η̄ range is the record's); `det_sign`, `L`: the case's verified
  /// sign and lower bound of |det H̄_g| (so sign·N ≥ L on every box).
  Kappa(const CaseParams& p, const SymMat3& W, int det_sign, double L);
  ~Kappa() override;
  Kappa(const Kappa&) = delete;
  Kappa& operator=(const Kappa&) = delete;

  /// W_g positive definite (leading minors > 0) and W11 (W⁻¹)11 ≤ 25, both proven in Arb:
  /// the end reduction holds. Nothing else may be confirmed otherwise.
  bool end_reduction_valid() const;

  /// Enclosure of κ at α = 2π(u1, u2), η̄ at the end e (0: lo, 1: hi) (Arb: the reference
  /// of the tests).
  std::array<double, 2> at_unit_point(double u1, double u2, int e) const;
  /// The natural extension of κ over the α box of `box` at the end e, in the arithmetic
  /// confirm uses (CGAL intervals, iv.hpp, on Arb's sin and cos converted outward).
  std::array<double, 2> enclose(const UnitBox& box, int e) const;

  /// Confirms κ ≤ bound on the α box of `box` (its η̄ part is ignored: the whole range),
  /// bisecting in α only; an evaluation is one α box at one η̄ end.
  Confirmation confirm(const UnitBox& box, double bound, int max_depth,
                       std::size_t max_evaluations) const override;

  struct Impl;

 private:
  Impl* impl_;
};

/// The 3-D constant records: a norm on α box × η̄ range, bisected in α and η̄ (none of these
/// is monotone in η̄, so there is no end reduction). The box's η̄ part is unit coordinates
/// over [eta_lo, eta_hi] of `p`. Transcribed from (35)–(37) and these derivations, and
/// evaluated in CGAL's directed-rounding intervals (iv.hpp) on sin, cos from Arb converted
/// outward, except kFg (its atan: Arb balls throughout):
/// - kInvHg: ‖H̄_g⁻¹‖_F ≥ ‖H̄_g⁻¹‖₂ (proofs/appendix-bounds.md §5), from
///   N H̄_g⁻¹ = [ (P + η̄(f_c1 G − A))√d   −G√d   A d^{3/2} ]
///             [ f_c3 g2 − f_c2 b2 + η̄(f_c3 a2 + f_c1 g2 − f_c1 f_c2 a2 − b2)   a2 f_c2 − g2   B d
///             ] [ f_c2 b1 − f_c3 g1 + η̄(f_c1 f_c2 a1 + b1 − f_c3 a1 − f_c1 g1)   g1 − a1 f_c2   C
///             d ]
///   with a, g, b = ∂f_c1, ∂f_c3, ∂f_c4 /∂α, G = a1 g2 − a2 g1, P = b1 g2 − b2 g1 and A, B, C,
///   d, N as for κ: ‖H̄_g⁻¹‖_F² = Σ (N H̄_g⁻¹)ᵢⱼ² / N², with sign·N ≥ L;
/// - kFg: |f_g| = |(f_c1, f_c4 + η̄ f_c1²/2, atan w)|, w = f_c3 + η̄ f_c1 (35)–(36);
/// - kX4: |x4*| = |f_c2 + η̄| / (1 + w²)^{3/2} (x4* = f4 + η̄, (36));
/// - kDfDeta: |∂f_g/∂η̄| = |(0, f_c1²/2, f_c1/(1 + w²))|.
/// ε_f of the Appendix is max(sup|f_g|, sup|x4*|), and D is sup|∂f_g/∂η̄|. det_sign and L
/// are used by kInvHg only.
/// - kF12: |f_12| = |(f1, f2)|;
/// - kSigma1: σ1 = |A_g H̄_g e1| = |(cos f3 + f2 x4*, sin f3 − f1 x4*, x4*)|, cos f3 = 1/√d,
///   sin f3 = w/√d (f3 = atan w);
/// - kQ0, kBeta1, kBeta0: the lower-order terms of proofs/appendix-bounds.md §6 for the class
///   constants and gains of ClassConsts: q0 = ‖A_g‖ ff, β1 = |b| |e1ᵀH̄_g⁻¹| (‖A_g‖ K + M3),
///   β0 = |b| |e1ᵀH̄_g⁻¹| ff, with ‖A_g‖ = (|f_12| + √(|f_12|² + 4))/2,
///   ff = |∂f_g/∂η̄| η̇ + M + M3 |f_12| and |b|² = cᵀ W_g c, c = H̄_g⁻¹ e3;
/// - kRho22: the |z|-linear coefficient of controller (22) (§7): ρ22 = |e1ᵀH̄_g⁻¹| |A_g e3| ff,
///   |A_g e3|² = 1 + |f_12|² (A_g of (17)).
enum class NormKind { kInvHg, kFg, kX4, kDfDeta, kF12, kSigma1, kQ0, kBeta1, kBeta0, kRho22 };

/// The class constants and gains the lower-order terms use (the certificate's `question`):
/// M = u_r_max, M3 = u_r3_max, η̇ = eta_bar_dot_max, K ≥ ‖K_g‖₂ (k_norm_upper), W_g, and
/// for controller (22) K_g's diagonal (k, k, k3).
struct ClassConsts {
  SymMat3 W{1, 0, 0, 1, 0, 1};
  double u_r_max = 0, u_r3_max = 0, eta_bar_dot_max = 0, K_norm = 0;
  std::array<double, 3> K_diag{1, 1, 1};
};

/// ‖K‖₂ ≤ sqrt(‖K‖₁ ‖K‖∞), rounded up (K row-major).
double k_norm_upper(const std::array<double, 9>& K);
/// λ_min((K + Kᵀ)/2) ≥ min_i (S_ii − Σ_{j≠i} |S_ij|) (Gershgorin), rounded down.
double lambda_min_lower(const std::array<double, 9>& K);

class NormClaim final : public ConstantClaim {
 public:
  NormClaim(NormKind kind, const CaseParams& p, int det_sign, double L, const ClassConsts& q = {});
  ~NormClaim() override;
  NormClaim(const NormClaim&) = delete;
  NormClaim& operator=(const NormClaim&) = delete;

  /// Enclosure of the norm at the unit point u (Arb: the reference of the tests).
  std::array<double, 2> at_unit_point(const std::array<double, 3>& u) const;
  /// The engine's natural extension of the norm over `box`, in the arithmetic its confirm
  /// uses: CGAL intervals (iv.hpp) for every kind but kFg, Arb balls for kFg (atan).
  std::array<double, 2> enclose(const UnitBox& box) const;

  Confirmation confirm(const UnitBox& box, double bound, int max_depth,
                       std::size_t max_evaluations) const override;

  /// For a kBeta1 claim: β1 ≤ bound1 and β0 ≤ bound0 on the same box, β0 of this claim's
  /// case and class (the record β0 of the same case answers the same question), each
  /// confirmed as `confirm` would (its own evaluations, budget and bisection), evaluating
  /// their common factor |b|²|e1ᵀH̄_g⁻¹|² once where both are open. Neither is confirmed
  /// for another kind.
  std::array<Confirmation, 2> confirm_with_beta0(const UnitBox& box, double bound1, double bound0,
                                                 int max_depth, std::size_t max_evaluations) const;

  struct Impl;

 private:
  Impl* impl_;
};

/// κ22 of controller (22) for K_g = diag(k, k, k3) (proofs/appendix-bounds.md §7),
/// transcribed from (14), (17), (21)–(22) of the paper: B_g⁻¹ = H̄_g⁻¹ A_g⁻¹ R̄(−z3), so with
/// ẑ = R̄(−z3) z_g (K_g and Ĵ commute with R̄) the z-linear part of x5* is −e1ᵀH̄_g⁻¹ M ẑ,
///   M = A_g⁻¹ K_g + u_r3 Ĵ,  A_g⁻¹ = I − n e3ᵀ, n = (f2, −f1, 0) (17),
///   Ĵ = [[0, 1, 0], [−1, 0, 0], [0, 0, 0]] (p_g's z-part u_r3 (g̃2, −g̃1, 0), (14)),
/// and the coupling term of (42') is x̃4 x5* dᵀẑ, d = A_g e3 = (f2, −f1, 1). With
/// c = Mᵀ H̄_g⁻ᵀ e1, |cᵀẑ dᵀẑ| ≤ κ(c, d) ẑᵀK_gẑ for the K-weighted Cauchy–Schwarz form
///   κ(c, d) = ( |K^{−1/2}c| |K^{−1/2}d| + |cᵀK⁻¹d| ) / 2,
/// the largest |eigenvalue| of (c dᵀ + d cᵀ)/2 in the metric of K_g. κ22 is the supremum over
/// α, η̄ and u_r3 = ±M3 (convex in u_r3: the ends suffice), so a claim κ22 ≤ bound on a box is
/// four claims, one per branch (|K^{−1/2}c||K^{−1/2}d| ± cᵀK⁻¹d)/2 at u_r3 = ±M3, each
/// confirmed on the box (bisected in α and η̄ until every branch is). e1ᵀH̄_g⁻¹ is row 1 of
/// N H̄_g⁻¹ (NormClaim, kInvHg) over N. Arb.
class Kappa22 final : public ConstantClaim {
 public:
  /// `q`: M3 = u_r3_max and K_diag (k, k, k3) with k, k3 > 0 (the caller checks).
  Kappa22(const CaseParams& p, int det_sign, double L, const ClassConsts& q);
  ~Kappa22() override;

  /// Enclosure of κ22 (the largest branch) at the unit point u.
  std::array<double, 2> at_unit_point(const std::array<double, 3>& u) const;
  Confirmation confirm(const UnitBox& box, double bound, int max_depth,
                       std::size_t max_evaluations) const override;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;  // not copyable
};

}  // namespace skateproof::checker
