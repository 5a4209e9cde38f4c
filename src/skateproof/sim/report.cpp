#include "skateproof/sim/report.hpp"

#include <cmath>
#include <set>

#include "skateproof/control/controller.hpp"
#include "skateproof/sim/closed_loop.hpp"

namespace skateproof::sim {
namespace {

[[noreturn]] void fail(const std::string& file, const std::string& key, const std::string& what) {
  throw InputError(file + ": " + key + ": " + what);
}

double json_number(const std::string& file, const std::string& key, const nlohmann::json& j) {
  if (!j.is_number()) fail(file, key, "expected a number");
  const double x = j.get<double>();
  if (!std::isfinite(x)) fail(file, key, "must be finite");
  return x;
}

template <typename V>
nlohmann::ordered_json arr(const V& v) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v(i));
  return a;
}

}  // namespace

ControlQuery parse_control_query(const std::string& file, const std::string& text) {
  if (text.size() > kMaxStateBytes)
    fail(file, "(file)",
         "too large (" + std::to_string(text.size()) + " bytes; the limit is " +
             std::to_string(kMaxStateBytes) + ")");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // parse_error, and out_of_range for 1e999
    fail(file, "(file)", std::string("JSON syntax error: ") + e.what());
  }
  if (!j.is_object()) fail(file, "(file)", "expected one JSON object");
  const std::set<std::string> allowed = {"t",    "x",       "g_r",         "alpha",
                                         "beta", "eta_bar", "eta_bar_dot", "theta_bar"};
  for (const auto& [k, v] : j.items())
    if (!allowed.count(k)) fail(file, k, "unknown key");
  auto get = [&](const char* k) -> const nlohmann::json& {
    if (!j.contains(k)) fail(file, k, "missing key");
    return j.at(k);
  };
  auto vec = [&](const char* k, std::size_t n) {
    const nlohmann::json& a = get(k);
    if (!a.is_array() || a.size() != n)
      fail(file, k, "expected an array of " + std::to_string(n) + " numbers");
    std::vector<double> v;
    for (std::size_t i = 0; i < n; ++i)
      v.push_back(json_number(file, std::string(k) + "[" + std::to_string(i) + "]", a[i]));
    return v;
  };
  ControlQuery q;
  q.t = json_number(file, "t", get("t"));
  const auto x = vec("x", 7), gr = vec("g_r", 3), al = vec("alpha", 2);
  for (int i = 0; i < 7; ++i) q.s(i) = x[i];
  q.s(idx::xr) = gr[0];
  q.s(idx::yr) = gr[1];
  q.s(idx::thr) = gr[2];
  q.s(idx::a1) = al[0];
  q.s(idx::a2) = al[1];
  q.s(idx::beta) = json_number(file, "beta", get("beta"));
  q.s(idx::eta) = json_number(file, "eta_bar", get("eta_bar"));
  q.s(idx::eta_dot) = json_number(file, "eta_bar_dot", get("eta_bar_dot"));
  q.s(idx::theta_bar) = json_number(file, "theta_bar", get("theta_bar"));
  return q;
}

nlohmann::ordered_json control_report(const Scenario& sc, const ControlQuery& q) {
  if (q.t < sc.reference.t_begin() || q.t > sc.reference.t_end())
    fail(sc.source, "t", "outside the chart's time range");
  const int piece = sc.reference.piece_index(q.t);
  const Vec3<double> ur = sc.reference.u_r_piece(piece, q.t);
  const Mode mode = mode_for(sc.control, ur(0));
  const ControlEval e =
      evaluate_controller(sc.control, mode, ur, sc.reference.u_r_dot_piece(piece, q.t), q.s);
  const ClState<double> sd = closed_loop_state_dot(sc, e, q.s);
  nlohmann::ordered_json o;
  o["t"] = q.t;
  // mu is 0 or 1 (an index of the transverse function), printed as the integer it is.
  o["mode"] = {{"eps1", mode.eps1}, {"eps3", mode.eps3}, {"mu", static_cast<int>(mode.mu)}};
  o["u_r"] = arr(ur);
  o["eta_star"] = e.s1.eta_star;
  Eigen::Vector4d f;
  f << e.s1.tv.f_g, e.s1.tv.x4_star - q.s(idx::eta);  // f4 = x4* − η̄_r (35)
  o["f"] = arr(f);
  o["g_tilde"] = arr(e.s1.g_tilde);
  o["z_g"] = arr(e.s1.z_g);
  o["det_Hg_bar"] = transverse::det3(H_g_bar(e.s1.tv));
  o["x_star"] = arr(e.x_star);
  o["x_star_dot"] = arr(e.x_star_dot);
  o["alpha_dot"] = {e.s1.v_g(1), e.s1.v_g(2)};
  o["xi"] = arr(e.s2.xi);
  o["p_xi"] = arr(e.s2.p_xi);
  o["z_xi"] = arr(e.s2.z_xi);
  o["u"] = {e.u1, e.u2};
  o["beta_dot"] = e.beta_dot;
  o["tau_psi"] = e.tau_psi;
  o["phi_dot"] = e.phi_dot;
  o["sat_gain"] = e.sat_gain;
  o["state_names"] = nlohmann::ordered_json::array();
  for (auto n : kStateNames) o["state_names"].push_back(std::string(n));
  o["state_dot"] = arr(sd);
  return o;
}

}  // namespace skateproof::sim
