#include "skateproof/sim/scenario.hpp"

#include <Eigen/Cholesky>
#include <filesystem>

#include "skateproof/io/toml_check.hpp"
#include "skateproof/sim/scenario_toml.hpp"

namespace skateproof {
namespace {

using tomlcheck::fail;

std::vector<double> number_array(const std::string& file, const std::string& key,
                                 const toml::node& n, std::size_t size) {
  const toml::array* a = n.as_array();
  if (!a || a->size() != size)
    fail(file, key, "expected an array of " + std::to_string(size) + " numbers");
  std::vector<double> v;
  for (std::size_t i = 0; i < size; ++i)
    v.push_back(tomlcheck::number(file, key + "[" + std::to_string(i) + "]", *a->get(i)));
  return v;
}

// A 3×3 gain: either its diagonal [a, b, c] or three rows [[..], [..], [..]].
Eigen::Matrix3d gain_matrix(const std::string& file, const toml::table& t,
                            const std::string& prefix, const std::string& name, bool symmetric) {
  const std::string key = prefix + "." + name;
  const toml::node& n = tomlcheck::require(file, t, prefix, name);
  const toml::array* a = n.as_array();
  if (!a || a->size() != 3) fail(file, key, "expected a diagonal [a, b, c] or a 3×3 array of rows");
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  if (a->get(0)->is_array()) {
    for (int i = 0; i < 3; ++i) {
      const auto row = number_array(file, key + "[" + std::to_string(i) + "]", *a->get(i), 3);
      for (int j = 0; j < 3; ++j) m(i, j) = row[j];
    }
  } else {
    const auto d = number_array(file, key, n, 3);
    for (int i = 0; i < 3; ++i) m(i, i) = d[i];
  }
  if (symmetric && !m.isApprox(m.transpose(), 0.0)) fail(file, key, "must be symmetric");
  const Eigen::Matrix3d sym = 0.5 * (m + m.transpose());
  Eigen::LLT<Eigen::Matrix3d> llt(sym);
  if (llt.info() != Eigen::Success) fail(file, key, "must be positive definite");
  return m;
}

double positive(const std::string& file, const std::string& key, double x) {
  if (!(x > 0)) fail(file, key, "must be positive");
  return x;
}

bool boolean(const std::string& file, const toml::table& t, const std::string& prefix,
             const std::string& name) {
  const toml::node& n = tomlcheck::require(file, t, prefix, name);
  const auto* b = n.as_boolean();
  if (!b) fail(file, prefix + "." + name, "expected true or false");
  return b->get();
}

int choice(const std::string& file, const toml::table& t, const std::string& prefix,
           const std::string& name, int a, int b) {
  const std::string key = prefix + "." + name;
  const long long v = tomlcheck::integer(file, key, tomlcheck::require(file, t, prefix, name));
  if (v != a && v != b)
    fail(file, key, "must be " + std::to_string(a) + " or " + std::to_string(b));
  return static_cast<int>(v);
}

}  // namespace

std::string resolve_path(const std::string& file, const std::string& rel) {
  const std::filesystem::path p(rel);
  if (p.is_absolute()) return rel;
  return (std::filesystem::path(file).parent_path() / p).lexically_normal().string();
}

void apply_params(const Params& p, ControlConfig& c) {
  c.plant = p.plant;
  c.eps1 = p.transverse.eps1;
  c.eps2 = p.transverse.eps2;
  c.eps3 = p.transverse.eps3;
  c.eps4 = p.transverse.eps4;
  c.eps5 = p.transverse.eps5;
  c.eps6 = p.transverse.eps6;
}

void parse_controller(const std::string& path, const toml::table& root, ControlConfig& c) {
  // [control]
  const toml::table& ct = tomlcheck::require_table(path, root, "", "control");
  tomlcheck::reject_unknown(
      path, ct, "control",
      {"step1", "step2", "K_g", "W_g", "eps_g", "K_xi", "W_xi", "eps_xi", "k7"});
  c.step1 = choice(path, ct, "control", "step1", 22, 24);
  c.step2 = choice(path, ct, "control", "step2", 32, 33);
  c.K_g = gain_matrix(path, ct, "control", "K_g", false);
  c.K_xi = gain_matrix(path, ct, "control", "K_xi", false);
  c.W_g = gain_matrix(path, ct, "control", "W_g", true);
  c.W_xi = gain_matrix(path, ct, "control", "W_xi", true);
  c.eps_g =
      positive(path, "control.eps_g", tomlcheck::require_number(path, ct, "control", "eps_g"));
  c.eps_xi =
      positive(path, "control.eps_xi", tomlcheck::require_number(path, ct, "control", "eps_xi"));
  c.k7 = tomlcheck::require_number(path, ct, "control", "k7");
  if (c.k7 < 0) fail(path, "control.k7", "must be non-negative");

  // [switching]
  const toml::table& sw = tomlcheck::require_table(path, root, "", "switching");
  tomlcheck::reject_unknown(path, sw, "switching", {"threshold", "mu_low", "mu_high", "sign"});
  c.threshold = tomlcheck::require_number(path, sw, "switching", "threshold");
  if (c.threshold < 0) fail(path, "switching.threshold", "must be non-negative");
  c.mu_low = choice(path, sw, "switching", "mu_low", 0, 1);
  c.mu_high = choice(path, sw, "switching", "mu_high", 0, 1);
  c.sign_switch = boolean(path, sw, "switching", "sign");

  // [filters]
  const toml::table& fl = tomlcheck::require_table(path, root, "", "filters");
  tomlcheck::reject_unknown(
      path, fl, "filters",
      {"eta_star_reg", "eta_damping", "eta_stiffness", "theta_gain", "theta_rate"});
  auto pos = [&](const toml::table& t, const char* table, const char* name) {
    return positive(path, std::string(table) + "." + name,
                    tomlcheck::require_number(path, t, table, name));
  };
  c.eta_reg = pos(fl, "filters", "eta_star_reg");
  c.eta_a = pos(fl, "filters", "eta_damping");
  c.eta_b = pos(fl, "filters", "eta_stiffness");
  c.theta_A = pos(fl, "filters", "theta_gain");
  c.theta_B = pos(fl, "filters", "theta_rate");
}

Scenario load_scenario(const std::string& path) {
  const toml::table root = tomlcheck::parse(path);
  tomlcheck::reject_unknown(path, root, "",
                            {"description", "params", "reference", "t_end", "plant", "control",
                             "switching", "filters", "initial", "integrator", "output"});
  if (const toml::node* d = root.get("description"))
    if (!d->as_string()) fail(path, "description", "expected a string");
  Scenario sc;
  sc.source = path;
  sc.params_path = resolve_path(path, tomlcheck::require_string(path, root, "", "params"));
  sc.reference_path = resolve_path(path, tomlcheck::require_string(path, root, "", "reference"));

  // [plant]
  const toml::table& pl = tomlcheck::require_table(path, root, "", "plant");
  tomlcheck::reject_unknown(path, pl, "plant", {"model", "friction_k", "tau_max"});
  const std::string model = tomlcheck::require_string(path, pl, "plant", "model");
  if (model == "physical") {
    sc.plant = PlantKind::kPhysical;
  } else if (model == "nominal") {
    sc.plant = PlantKind::kNominal;
  } else {
    fail(path, "plant.model", "expected \"physical\" or \"nominal\"");
  }
  sc.friction_k = tomlcheck::require_number(path, pl, "plant", "friction_k");
  if (sc.friction_k < 0) fail(path, "plant.friction_k", "must be non-negative");
  ControlConfig& c = sc.control;
  if (pl.get("tau_max"))
    c.tau_max =
        positive(path, "plant.tau_max", tomlcheck::require_number(path, pl, "plant", "tau_max"));

  parse_controller(path, root, c);

  auto pos = [&](const toml::table& t, const char* table, const char* name) {
    return positive(path, std::string(table) + "." + name,
                    tomlcheck::require_number(path, t, table, name));
  };
  // [integrator], [output], t_end
  const toml::table& in = tomlcheck::require_table(path, root, "", "integrator");
  tomlcheck::reject_unknown(path, in, "integrator", {"abs_tol", "rel_tol", "dt0"});
  sc.abs_tol = pos(in, "integrator", "abs_tol");
  sc.rel_tol = pos(in, "integrator", "rel_tol");
  sc.dt0 = pos(in, "integrator", "dt0");
  const toml::table& out = tomlcheck::require_table(path, root, "", "output");
  tomlcheck::reject_unknown(path, out, "output", {"sample"});
  sc.sample = pos(out, "output", "sample");
  sc.t_end = tomlcheck::require_number(path, root, "", "t_end");

  // [initial]
  const toml::table& ini = tomlcheck::require_table(path, root, "", "initial");
  tomlcheck::reject_unknown(path, ini, "initial",
                            {"g", "g_r", "phi", "v_x", "psi", "psi_dot", "alpha", "beta", "eta_bar",
                             "eta_bar_dot", "theta_bar"});
  const auto g = number_array(path, "initial.g", tomlcheck::require(path, ini, "initial", "g"), 3);
  const auto gr =
      number_array(path, "initial.g_r", tomlcheck::require(path, ini, "initial", "g_r"), 3);
  const auto al =
      number_array(path, "initial.alpha", tomlcheck::require(path, ini, "initial", "alpha"), 2);
  auto num = [&](const char* name) {
    return tomlcheck::require_number(path, ini, "initial", name);
  };
  const double phi = num("phi");
  if (!(phi > -1.5 && phi < 1.5))
    fail(path, "initial.phi", "must lie in (-1.5, 1.5) rad (|φ| < π/2)");
  sc.initial_physical << g[0], g[1], g[2], phi, num("v_x"), num("psi"), num("psi_dot");

  // Parameter file and chart (after our own keys, so our errors come first).
  sc.params = load_params(sc.params_path);
  sc.reference = load_reference(sc.reference_path);
  apply_params(sc.params, c);
  sc.t_start = sc.reference.t_begin();
  if (!(sc.t_end > sc.t_start)) fail(path, "t_end", "must be greater than the chart's first t0");
  if (sc.t_end > sc.reference.t_end())
    fail(path, "t_end",
         "beyond the chart's last t1 (" + std::to_string(sc.reference.t_end()) + ")");

  const Vec7 x10 = to_model10(c.plant, sc.initial_physical);
  sc.initial.setZero();
  for (int i = 0; i < 7; ++i) sc.initial(i) = x10(i);
  sc.initial(idx::xr) = gr[0];
  sc.initial(idx::yr) = gr[1];
  sc.initial(idx::thr) = gr[2];
  sc.initial(idx::a1) = al[0];
  sc.initial(idx::a2) = al[1];
  sc.initial(idx::beta) = num("beta");
  sc.initial(idx::eta) = num("eta_bar");
  sc.initial(idx::eta_dot) = num("eta_bar_dot");
  sc.initial(idx::theta_bar) = num("theta_bar");
  return sc;
}

}  // namespace skateproof
