#include "skateproof/sim/scenario.hpp"

#include "skateproof/control/controller_file.hpp"
#include "skateproof/io/toml_check.hpp"
#include "skateproof/sim/scenario_toml.hpp"

namespace skateproof::sim {
namespace {

using tomlcheck::fail;

double positive(const std::string& file, const std::string& key, double x) {
  if (!(x > 0)) fail(file, key, "must be positive");
  return x;
}

}  // namespace

std::string resolve_path(const std::string& file, const std::string& rel) {
  return tomlcheck::resolve_path(file, rel);
}

void apply_params(const model::Params& p, ControlConfig& c) {
  c.plant = p.plant;
  c.transverse = p.transverse;
}

std::string parse_controller(const std::string& path, const toml::table& root, ControlConfig& c) {
  return controller_of(path, root, c);
}

Scenario load_scenario(const std::string& path) {
  return parse_scenario(tomlcheck::read_text(path), path);
}

Scenario parse_scenario(const std::string& text, const std::string& path) {
  const toml::table root = tomlcheck::parse_text(text, path);
  tomlcheck::reject_unknown(path, root, "",
                            {"description", "params", "reference", "controller", "t_end", "plant",
                             "control", "switching", "filters", "initial", "integrator", "output"});
  Scenario sc;
  if (const toml::node* d = root.get("description")) {
    if (!d->as_string()) fail(path, "description", "expected a string");
    sc.description = d->as_string()->get();
  }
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

  sc.controller_path = parse_controller(path, root, c);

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
  sc.params = model::load_params(sc.params_path);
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

}  // namespace skateproof::sim
