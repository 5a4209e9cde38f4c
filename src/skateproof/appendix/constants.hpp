#pragma once
/// The certified suprema of a CertifyResult as the inputs of the Appendix bounds
/// (io/bounds.hpp): one conversion, used by `bounds` and by `montecarlo`. Header only.
#include <algorithm>

#include "skateproof/certify/certify.hpp"
#include "skateproof/appendix/bounds.hpp"

namespace skateproof::certify {

/// Requires a certified result computed with constants.
inline bounds::CertifiedConstants appendix_constants(const CertifyResult& cr, const Params& p) {
  bounds::CertifiedConstants k;
  k.eps_f = cr.eps_f_upper;
  k.eps_h = cr.eps_h_upper;
  k.inv_Hg_norm = cr.inv_Hg_norm_upper;
  k.dfg_deta_norm = cr.dfg_deta_norm_upper;
  for (const auto& c : cr.cases) k.f_g_sup = std::max(k.f_g_sup, c.f_g_sup);
  k.eta_lo = p.domain.eta_lo;
  k.eta_hi = p.domain.eta_hi;
  return k;
}

}  // namespace skateproof::certify
