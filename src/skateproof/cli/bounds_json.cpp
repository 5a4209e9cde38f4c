#include "skateproof/cli/bounds_json.hpp"

#include <algorithm>
#include <cmath>

namespace skateproof::appendix {

nlohmann::json to_json(const Supremum& s) {
  return {{"upper", s.upper},
          {"attained", s.attained},
          {"at",
           {{"alpha1", s.at[0]},
            {"alpha2", s.at[1]},
            {"eta_bar", s.at[2]},
            {"mu", s.mu},
            {"eps_sign", s.eps_sign}}},
          {"boxes", s.boxes},
          {"converged", s.converged}};
}

nlohmann::json domain_json(double eta_lo, double eta_hi) {
  return {{"alpha", "T^2"}, {"eta_bar", {eta_lo, eta_hi}}};
}

}  // namespace skateproof::appendix

namespace skateproof::bounds {

namespace {
nlohmann::json sup_json(const appendix::Supremum& s) { return appendix::to_json(s); }
nlohmann::json finite_or_null(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}
}  // namespace

nlohmann::json to_json(const BoundsResult& r, const BoundsInput& in) {
  nlohmann::json j;
  j["bounds_file"] = in.source;
  j["description"] = in.description;
  j["regime"] = to_string(r.regime);
  j["reason"] = r.reason;
  j["proven"] = r.regime == Regime::kProven;
  j["step1"] = in.gains.step1;
  j["eta_bar_range"] = {-r.eta_max, r.eta_max};
  j["kappa"] = sup_json(r.kappa);
  if (r.kappa_used != r.kappa.upper) j["kappa"]["used_test_hook"] = r.kappa_used;
  j["kappa_eps5"] = {{"upper", r.kappa_eps5_upper}, {"attained", r.kappa_eps5_attained}};
  j["eps5_bar_lower"] = r.eps5_bar_lower;
  j["limsup"] = {{"x4_tilde", r.limsup_x4},
                 {"x5_tilde", r.limsup_x5},
                 {"z_g", finite_or_null(r.limsup_z_g)},
                 {"g_tilde", finite_or_null(r.limsup_g)}};
  j["relaxation_rate_lower"] = r.regime == Regime::kProven ? nlohmann::json(r.relaxation_rate_lower)
                                                           : nlohmann::json(nullptr);
  nlohmann::json s;
  s["domain"] = appendix::domain_json(-r.eta_max, r.eta_max);
  s["inv_Hg_norm"] = sup_json(r.inv_Hg);
  s["sigma1"] = sup_json(r.sigma1);
  s["f_12"] = sup_json(r.f12);
  s["dfg_deta_norm"] = sup_json(r.dfg_deta);
  s["x4_star"] = sup_json(r.x4_star);
  s["f_g"] = sup_json(r.f_g);
  s["x5_limsup"] = sup_json(r.x5);
  if (r.step1 == 24) {
    s["q0"] = sup_json(r.q0);
    s["beta1"] = sup_json(r.beta1);
    s["beta0"] = sup_json(r.beta0);
  } else {
    s["rho22"] = sup_json(r.rho22);
  }
  s["eps_h"] = {{"upper", r.eps_h.upper()}};
  s["eps_f"] = {{"upper", std::max(r.f_g.upper, r.x4_star.upper)}};
  j["suprema"] = s;
  if (r.regime == Regime::kProven) {
    const Relaxation rl = r.relax(r.limsup_x4, r.limsup_x5);
    j["small_gain"] = {{"a_lower", rl.a}, {"b1_upper", rl.b1}, {"b0_upper", rl.b0}};
  } else {
    j["small_gain"] = nullptr;
  }
  j["lambda_min_lower"] = r.lambda_min.lower();
  j["K_g_norm_upper"] = r.K_norm.upper();
  j["inputs"] = {{"u_r_max", in.reference.u_r_max},
                 {"u_r3_max", in.reference.u_r3_max},
                 {"eta_bar_max", in.reference.eta_bar_max},
                 {"eta_bar_dot_max", in.reference.eta_bar_dot_max},
                 {"eps_g", in.gains.eps_g}};
  j["boxes"] = r.boxes;
  return j;
}

}  // namespace skateproof::bounds
