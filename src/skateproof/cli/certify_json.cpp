#include "skateproof/cli/certify_json.hpp"

#include "skateproof/cli/bounds_json.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace skateproof::certify {

namespace {

// The engine's stop, as the JSON names it.
const char* stop_text(bnb::Stop s) {
  switch (s) {
    case bnb::Stop::kConverged:
      return "converged";
    case bnb::Stop::kNegative:
      return "negative point";
    case bnb::Stop::kBoxBudget:
      return "box budget";
    case bnb::Stop::kTimeBudget:
      return "time budget";
    default:
      return "depth limit";
  }
}

nlohmann::json point_json(const std::array<double, 3>& q) { return {q[0], q[1], q[2]}; }

// A proven upper bound, or null when it was not computed (never a 0 that reads as a bound).
nlohmann::json bound(bool computed, double x) {
  return computed ? nlohmann::json(x) : nlohmann::json();
}

nlohmann::json det_json(const std::vector<const CaseResult*>& cs, bool constants) {
  double L = std::numeric_limits<double>::infinity(), U = L, maxu = 0;
  int sign = 0;
  bool first = true, certified = true;
  nlohmann::json witness = nullptr;
  for (const CaseResult* c : cs) {
    U = std::min(U, c->min_abs_upper);
    maxu = std::max(maxu, c->max_abs_upper);
    if (c->verdict != Verdict::kCertified) certified = false;
    L = std::min(L, c->verdict == Verdict::kCertified ? c->min_abs_lower : 0.0);
    if (first)
      sign = c->sign, first = false;
    else if (sign != c->sign)
      sign = 0;
    if (c->witness && witness.is_null())
      witness = {{"positive", point_json(c->witness->positive)},
                 {"negative", point_json(c->witness->negative)}};
  }
  if (!certified) sign = 0;
  return {{"min_abs_lower", L},
          {"min_abs_upper", U},
          {"sign", sign},
          {"max_abs_upper", bound(constants, maxu)},
          {"witness", witness}};
}

}  // namespace

nlohmann::json to_json(const CertifyResult& r, const appendix::DomainSuprema* sup,
                       const model::Params& prm) {
  std::vector<const CaseResult*> all;
  for (const auto& c : r.cases) all.push_back(&c);
  nlohmann::json j;
  j["verdict"] = to_string(r.verdict);
  j["params"] = prm.source;
  j["condition_38"] = r.condition_38;
  const bool k = r.max_det;
  j["det_Hg"] = det_json(all, k);
  // eps5 eps6 / 2 as the nearest double, null where it underflows (0 or subnormal: not the
  // value to within rounding); value_lower, value_upper and sign hold there too.
  const double half = prm.transverse.eps5 * prm.transverse.eps6 / 2;
  j["det_Hxi"] = {{"value_lower", r.det_Hxi_lower},
                  {"value_upper", r.det_Hxi_upper},
                  {"sign", r.det_Hxi_sign},
                  {"half_eps5_eps6", std::fabs(half) >= std::numeric_limits<double>::min()
                                         ? nlohmann::json(half)
                                         : nlohmann::json()},
                  {"search_lower", r.det_Hxi_search_lower},
                  {"search_upper", r.det_Hxi_search_upper},
                  {"contains_half_eps5_eps6", r.det_Hxi_contains_half_eps5_eps6}};
  // appendix/domain.hpp: the code of `bounds`, over this file's domain; upper ends proven,
  // `attained` proven at a point (for ‖H̄_g⁻¹‖: upper of the Frobenius norm, attained 2-norm).
  if (sup) {
    nlohmann::json s;
    s["domain"] = appendix::domain_json(sup->eta_lo, sup->eta_hi);
    s["f_g"] = appendix::to_json(sup->f_g);
    s["x4_star"] = appendix::to_json(sup->x4_star);
    s["inv_Hg_norm"] = appendix::to_json(sup->inv_Hg);
    s["dfg_deta_norm"] = appendix::to_json(sup->dfg_deta);
    s["eps_f"] = {{"upper", sup->eps_f_upper()}};
    s["eps_h"] = {{"upper", sup->eps_h.upper()}};
    j["suprema"] = s;
  } else {
    j["suprema"] = nullptr;
  }
  j["boxes"] = r.boxes;
  j["seconds"] = r.seconds;
  j["cases"] = nlohmann::json::array();
  for (std::size_t i = 0; i < r.cases.size(); ++i) {
    const CaseResult& c = r.cases[i];
    nlohmann::json cj;
    cj["mu"] = c.mu;
    cj["eps_sign"] = c.eps_sign;
    cj["eps1"] = c.eps_sign * prm.transverse.eps1;
    cj["eps3"] = c.eps_sign * prm.transverse.eps3;
    cj["verdict"] = to_string(c.verdict);
    cj["det_Hg"] = det_json({&c}, k);
    cj["det_Hg"]["min_abs_upper_at"] = point_json(c.U_point);
    // This case's own upper bounds over the domain of the top-level `suprema`.
    if (sup)
      cj["suprema"] = {{"eps_f_upper", sup->case_eps_f_upper(i)},
                       {"f_g_upper", sup->f_g.case_upper.at(i)},
                       {"x4_star_upper", sup->x4_star.case_upper.at(i)},
                       {"inv_Hg_norm_upper", sup->inv_Hg.case_upper.at(i)},
                       {"dfg_deta_norm_upper", sup->dfg_deta.case_upper.at(i)},
                       {"by_symmetry", bool(sup->f_g.case_by_symmetry.at(i))}};
    else
      cj["suprema"] = nullptr;
    cj["max_abs_upper_by_symmetry"] = k && c.max_det_by_symmetry;
    cj["boxes"] = c.boxes;
    cj["leaves"] = c.leaves.size();
    cj["remaining_boxes"] = c.remaining_boxes;
    cj["stop"] = stop_text(c.stop);
    cj["undecided_reason"] = c.verdict == Verdict::kUndecided
                                 ? nlohmann::json(undecided_reason(c, kBudgetFlags))
                                 : nlohmann::json();
    cj["seconds"] = c.seconds;
    j["cases"].push_back(cj);
  }
  return j;
}

}  // namespace skateproof::certify
