#pragma once
/// The soundness oracle: an accepted certificate's claim, re-evaluated by other means than the
/// checker's (Arb balls, CGAL boxes, 128-bit measures).
#include <optional>
#include <string>

#include "cert_model.hpp"

namespace skateproof::fuzz {

/// The first way the claim of c is false, or nothing. Checks that the cases are those the
/// parameters call for and the values hash matches; the tiling of each case's domain, again,
/// in exact rationals (GMP): every cell inside [0,1]³, pairwise interior-disjoint, measures
/// summing to 1; the minima (0 < result L ≤ case L ≤ every bound); and det_sign·det H̄_g ≥ bound at
/// sample points of every box (its 8 corners, centre and random points), evaluated in MPFR at
/// 256 bits from the closed form det H̄_g = Nc(α)/(1 + w²)^{3/2} of the Coq development
/// (Skateproof.v: Nc, w, det_Hg_bar_Nc). A point that fails at 256 bits is re-evaluated at
/// 4000 bits before it is reported. Constant records (kappa24, inv_hg, f_g, x4_star,
/// dfg_deta): their structure, and the quantity ≤ bound at the same kind of sample points (η̄
/// inside the record's range too), in MPFR: κ and ‖H̄_g⁻¹‖_F from the raw H̄_g⁻¹ of (18)–(19),
/// |f_g|, |x4*| and |∂f_g/∂η̄| from (35)–(37) as written.
std::optional<std::string> oracle_failure(const CertModel& c);

}  // namespace skateproof::fuzz
