#pragma once
/// A simulation scenario (data/scenarios/*.toml): the parameter file and reference chart it
/// names, the controller's gains, filters, switching and saturation, the plant, the initial
/// condition, integrator tolerances and output sampling. Unknown or missing keys, wrong types
/// and non-finite numbers are errors (`FILE: KEY: problem`, InputError).
#include <string>

#include "skateproof/control/config.hpp"
#include "skateproof/control/state.hpp"
#include "skateproof/model/params.hpp"
#include "skateproof/reference/reference.hpp"
#include "skateproof/sim/plant.hpp"

namespace skateproof::sim {

enum class PlantKind { kPhysical, kNominal };

struct Scenario {
  std::string source, description;          // description: "" when the file has none
  std::string params_path, reference_path;  // resolved against the scenario's folder
  std::string controller_path;              // "" when the controller tables are inline
  model::Params params;
  Reference reference;
  ControlConfig control;
  PlantKind plant = PlantKind::kPhysical;
  double friction_k = 0;
  Vec7 initial_physical = Vec7::Zero();  // (x, y, θ, φ, v_x, ψ, ψ̇)
  ClState<double> initial;               // closed-loop state in model-(10) coordinates
  double abs_tol = 1e-9, rel_tol = 1e-9, dt0 = 1e-4;
  double t_start = 0, t_end = 0;
  double sample = 0.01;
};

Scenario load_scenario(const std::string& path);
/// The same on TOML text, named `path` in messages; the files it names are resolved against
/// the folder of `path` (the current one when it has none).
Scenario parse_scenario(const std::string& text, const std::string& path);

}  // namespace skateproof::sim
