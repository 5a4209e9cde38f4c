#include "skateproof/appendix/domain.hpp"

#include <algorithm>

namespace skateproof::appendix {

double DomainSuprema::eps_f_upper() const { return std::max(f_g.upper, x4_star.upper); }

double DomainSuprema::case_eps_f_upper(std::size_t i) const {
  return std::max(f_g.case_upper.at(i), x4_star.case_upper.at(i));
}

DomainSuprema domain_suprema(const model::Params& prm, const certify::CertifyResult& r,
                             const DomainOptions& o) {
  const std::vector<CaseSpec> cases = certified_cases(r);
  SupOptions so;
  so.eta_lo = prm.domain.eta_lo;
  so.eta_hi = prm.domain.eta_hi;
  so.max_boxes = o.max_boxes;
  so.tolerance = o.tolerance;
  so.use_symmetry = o.use_symmetry;
  DomainSuprema d;
  d.eta_lo = so.eta_lo;
  d.eta_hi = so.eta_hi;
  const auto sup = [&](Quantity q) {
    Supremum s = supremum(q, prm, cases, so);
    d.boxes += s.boxes;
    return s;
  };
  d.f_g = sup(Quantity::kFg);
  d.x4_star = sup(Quantity::kX4);
  d.inv_Hg = sup(Quantity::kInvHg);
  d.dfg_deta = sup(Quantity::kDfDeta);
  d.eps_h = eps_h_closed(prm.transverse.eps5, prm.transverse.eps6);
  return d;
}

CertifiedDomain certify_with_suprema(const model::Params& prm, const certify::CertifyOptions& co,
                                     bool suprema, const DomainOptions& o) {
  CertifiedDomain out;
  out.certified = certify::certify(prm, co);
  if (suprema && out.certified.verdict == certify::Verdict::kCertified)
    out.suprema = domain_suprema(prm, out.certified, o);
  return out;
}

}  // namespace skateproof::appendix
