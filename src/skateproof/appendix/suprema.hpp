#pragma once
/// The suprema of the sharp Appendix bounds (proofs/appendix-bounds.md §4–7), each the
/// supremum of a pointwise expression of appendix/coupling.hpp over α ∈ T², η̄ in a range given
/// by the caller (the class range [−E, E] for `bounds`, the certified domain for `certify`) and
/// every certified case (μ, sign), by the interval branch and bound of bnb/search.hpp:
/// a proven upper bound, and the value proven at the best point found (a lower bound).
/// Budgets are box counts only, so the results do not depend on timing or thread count.
/// This is the one home of these suprema: certify's printed constants come from here too
/// (appendix/domain.hpp).
#include <array>
#include <cstdint>
#include <vector>

#include "skateproof/appendix/coupling.hpp"
#include "skateproof/certify/certify.hpp"

namespace skateproof::appendix {

enum class Quantity {
  kKappa24,  // κ of (24), §4
  kKappa22,  // κ of (22) for K_g = diag(k, k, k3), §7
  kInvHg,    // ‖H̄_g⁻¹‖₂ (upper: Frobenius; attained: |H̄_g⁻¹v|/|v| at a point)
  kSigma1,   // |A_g H̄_g e1|
  kF12,      // |f_12|
  kDfDeta,   // |∂f_g/∂η̄|
  kX4,       // |x4*|
  kFg,       // |f_g|
  kBeta1,    // §6 β1
  kBeta0,    // §6 β0
  kQ0,       // §6 ‖A_g‖(D η̇ + M + M3 |f_12|)
  kRho22,    // §7
};

/// One case of the parameter set, with its certified sign of N(α) and min|det H̄_g| ≥ min_abs_lower.
struct CaseSpec {
  int mu = 0, eps_sign = 1, sign = 1;
  double min_abs_lower = 0;
};

/// Cases from a certified result (throws std::invalid_argument if not certified).
std::vector<CaseSpec> certified_cases(const certify::CertifyResult& cr);

struct SupOptions {
  double eta_lo = 0, eta_hi = 0;      // η̄ ∈ [eta_lo, eta_hi]
  std::uint64_t max_boxes = 400'000;  // per case and quantity
  double kappa_tolerance = 0.002;     // wanted relative gap upper/attained − 1 for κ
  double tolerance = 0.01;            // for the other suprema
  Mat3<double> W_g = Mat3<double>::Identity();
  Vec3<double> K_diag = Vec3<double>::Ones();  // (22) only
  ClassConstants k{};
  /// Search over (α, η̄) even where the η̄-end reduction is valid (tests compare the two).
  bool full_search = false;
  /// Keep the final partition of each case with its proven upper bounds (the certificate's
  /// constant records, docs/certificate.md).
  bool keep_leaves = false;
  /// Use symmetries S and M (transverse/symmetry.hpp, proofs/theorems/Symmetry.v) where they
  /// are proven to apply: for ‖H̄_g⁻¹‖, |f_g|, |x4*| and ‖∂f_g/∂η̄‖ on a symmetric η̄ range, a
  /// (μ, −) case has the supremum of (μ, +) and, for μ = 0, α1 ∈ [0, π] attains it. Never with
  /// keep_leaves: a certificate record covers its case's whole torus.
  bool use_symmetry = false;
};

/// Whether symmetries S and M apply to q (SupOptions::use_symmetry).
bool symmetric_quantity(Quantity q);

/// A dyadic cell of α × [−E, E] (level, index per axis, as bnb/cells.hpp) with a proven
/// upper bound of the quantity on it.
struct SupLeaf {
  std::array<std::uint8_t, 3> level{};  // η̄: 0 for the end-reduced (the whole range)
  std::array<std::uint32_t, 3> index{};
  double upper = 0;
};

struct Supremum {
  double upper = 0;     // proven: sup ≤ upper
  double attained = 0;  // proven: the expression is ≥ attained at `at` (case mu, eps_sign)
  std::array<double, 3> at{};
  int mu = 0, eps_sign = 1;
  std::uint64_t boxes = 0;
  bool converged = true;  // every case reached its tolerance within the box budget
  std::vector<std::vector<SupLeaf>> leaves;  // per case, with SupOptions::keep_leaves
  /// Per case of the list given (same order): its own proven upper bound, and whether it was
  /// taken from case (μ, +) by symmetry S rather than searched.
  std::vector<double> case_upper;
  std::vector<bool> case_by_symmetry;
};

/// Whether the supremum of q over η̄ ∈ [lo, hi] is, for every α, the larger of the values at
/// η̄ = lo and hi (proofs/appendix-bounds.md §4: nondecreasing in a function convex in η̄, or
/// convex in η̄, so for any interval): κ of (24) when (W_g)₁₁(W_g⁻¹)₁₁ ≤ 25 (proven in
/// interval arithmetic), and |f_12|. supremum() then searches over α only.
bool eta_end_reducible(Quantity q, const Mat3<double>& W);

/// The supremum of one quantity over every case.
Supremum supremum(Quantity q, const model::Params& p, const std::vector<CaseSpec>& cases,
                  const SupOptions& o);

/// X5 of (49'): sup over β of |(ε5ε6/4) sin 2β| + X|ε6 cos β| (1-D branch and bound).
Supremum x5_limsup(double eps5, double eps6, double X, std::uint64_t max_boxes);

/// ε_h = max_β |h(β)| in closed form (§3): the concave quadratic in s = sin²β, upper end.
Interval eps_h_closed(double eps5, double eps6);

}  // namespace skateproof::appendix
