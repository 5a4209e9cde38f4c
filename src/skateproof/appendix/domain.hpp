#pragma once
/// certify's Appendix constants: the suprema of |f_g|, |x4*|, ‖H̄_g⁻¹‖ and ‖∂f_g/∂η̄‖ over the
/// certified domain α ∈ T², η̄ ∈ [η_lo, η_hi] of the parameter file, and ε_h = max_β |h(β)|,
/// computed by the one code of appendix/suprema.hpp (the `bounds` command's suprema are the
/// same code over the class range |η̄| ≤ E instead), with symmetries S and M where proven.
#include <optional>
#include <vector>

#include "skateproof/appendix/suprema.hpp"
#include "skateproof/certify/certify.hpp"

namespace skateproof::appendix {

struct DomainOptions {
  std::uint64_t max_boxes = 200'000;  // per case and supremum
  double tolerance = 0.01;            // wanted relative gap of each supremum
  bool use_symmetry = true;           // SupOptions::use_symmetry
};

/// The suprema over the certified domain. Each Supremum holds its upper bound (proven), the
/// value proven at a point (a lower bound; for ‖H̄_g⁻¹‖ the 2-norm at that point, while the
/// upper bound is the Frobenius norm's) and per case its own upper bound.
struct DomainSuprema {
  double eta_lo = 0, eta_hi = 0;  // the domain of η̄ (α: all of T²)
  Supremum f_g, x4_star, inv_Hg, dfg_deta;
  Interval eps_h;  // max_β |h(β)| (39), closed form (eps_h_closed)
  /// ε_f of Prop. 4.1: max(sup |f_g|, sup |x4*|), over every case; per case with case_eps_f.
  double eps_f_upper() const;
  double case_eps_f_upper(std::size_t i) const;
  std::uint64_t boxes = 0;
};

/// The suprema for a certified result of `params` (throws std::invalid_argument if a case is
/// not certified).
DomainSuprema domain_suprema(const model::Params& params, const certify::CertifyResult& r,
                             const DomainOptions& o);

/// certify, then (when `suprema` and every case is certified) the domain suprema: the one
/// route of `certify` with its constants, for the command line, the Python module and the
/// benchmark.
struct CertifiedDomain {
  certify::CertifyResult certified;
  std::optional<DomainSuprema> suprema;
};
CertifiedDomain certify_with_suprema(const model::Params& params, const certify::CertifyOptions& co,
                                     bool suprema, const DomainOptions& o = {});

}  // namespace skateproof::appendix
