// `skateproof control` report and scenario validation.
#include <catch2/catch.hpp>
#include <fstream>
#include <string>

#include "skateproof/sim/closed_loop.hpp"
#include "skateproof/sim/report.hpp"
#include "skateproof/sim/scenario.hpp"

namespace {

using namespace skateproof;
const std::string kScenario = SKATEPROOF_SOURCE_DIR "/data/scenarios/paper-section5.toml";

const char* kState = R"({"t": 7.25, "x": [0.1, -0.2, 0.3, 0.4, 1.1, 0.05, -0.02],
  "g_r": [0.5, 0.1, 0.2], "alpha": [0.3, -1.0], "beta": 0.7,
  "eta_bar": 0.2, "eta_bar_dot": 0.01, "theta_bar": 0.25})";

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The shipped scenario made self-contained (its controller file's tables inline, where the
// edits below reach them; tests/control/controller_file_test.cpp checks the same errors in a
// controller file), with `from` replaced by `to`.
std::string scenario_error(const std::string& from, const std::string& to) {
  std::string text = slurp(kScenario);
  const std::string line = "controller = \"../controllers/paper-section5.toml\"\n";
  const auto ref = text.find(line);
  REQUIRE(ref != std::string::npos);
  text.erase(ref, line.size());
  const std::string ctl = slurp(SKATEPROOF_SOURCE_DIR "/data/controllers/paper-section5.toml");
  text += "\n" + ctl.substr(ctl.find("[control]"));
  const auto pos = text.find(from);
  REQUIRE(pos != std::string::npos);
  text.replace(pos, from.size(), to);
  const std::string path = SKATEPROOF_SOURCE_DIR "/data/scenarios/.report_test_tmp.toml";
  std::ofstream(path) << text;
  std::string msg;
  try {
    sim::load_scenario(path);
  } catch (const InputError& e) {
    msg = e.what();
  }
  std::remove(path.c_str());
  return msg;
}

}  // namespace

TEST_CASE("control report: keys, and state_dot in the input's order", "[sim][report]") {
  const sim::Scenario sc = sim::load_scenario(kScenario);
  const sim::ControlQuery q = sim::parse_control_query("state.json", kState);
  const auto j = sim::control_report(sc, q);
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  REQUIRE(keys == std::vector<std::string>{
                      "t",        "mode",        "u_r",      "eta_star",   "f",         "g_tilde",
                      "z_g",      "det_Hg_bar",  "x_star",   "x_star_dot", "alpha_dot", "xi",
                      "p_xi",     "z_xi",        "u",        "beta_dot",   "tau_psi",   "phi_dot",
                      "sat_gain", "state_names", "state_dot"});
  REQUIRE(j["f"].size() == 4);
  REQUIRE(j["state_dot"].size() == 16);
  const std::vector<std::string> names = j["state_names"];
  REQUIRE(names == std::vector<std::string>{"x1", "x2", "x3", "x4", "x5", "x6", "x7", "x_r", "y_r",
                                            "theta_r", "alpha1", "alpha2", "beta", "eta_bar",
                                            "eta_bar_dot", "theta_bar"});
  // state_dot in model-(10) coordinates: each entry is what its name says.
  const auto& sd = j["state_dot"];
  REQUIRE(sd[0].get<double>() == Approx(std::cos(0.3) * 1.1).epsilon(1e-14));  // ẋ1 = cos x3 x5
  REQUIRE(sd[2].get<double>() == Approx(0.4 * 1.1).epsilon(1e-14));            // ẋ3 = x4 x5
  REQUIRE(sd[3].get<double>() == j["u"][0].get<double>());                     // ẋ4 = u1
  REQUIRE(sd[6].get<double>() == 0.05);                                        // ẋ7 = x6
  REQUIRE(sd[9].get<double>() == j["u_r"][2].get<double>());                   // θ̇_r = u_r3
  REQUIRE(sd[10].get<double>() == j["alpha_dot"][0].get<double>());
  REQUIRE(sd[12].get<double>() == j["beta_dot"].get<double>());
  REQUIRE(sd[13].get<double>() == 0.01);          // η̄ filter
  REQUIRE(j["mode"]["mu"].get<double>() == 1.0);  // |u_r1| = 1.2
  // Agrees with the integrator's right-hand side mapped to (10) (nominal plant, same friction).
  sim::Scenario nom = sc;
  nom.plant = sim::PlantKind::kNominal;
  const sim::Regime reg = regime_between(nom, 7.25, 7.26, Saturation::kAuto);
  sim::SimVector y = from_closed_loop(nom, q.s), dy;
  sim::closed_loop_rhs(nom, reg, y, dy, 7.25);
  for (int i = 0; i < kStateDim; ++i) REQUIRE(sd[i].get<double>() == dy[i]);
}

TEST_CASE("control state JSON: one-line errors", "[sim][report]") {
  auto err = [](const std::string& text) {
    try {
      sim::parse_control_query("s.json", text);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  REQUIRE(err(kState).empty());
  std::string s = kState;
  REQUIRE(err(s.substr(0, s.size() - 1) + ", \"extra\": 1}") == "s.json: extra: unknown key");
  REQUIRE(err(R"({"t": 1})") == "s.json: x: missing key");
  REQUIRE(err(std::string(kState).replace(std::string(kState).find("0.7"), 3, "\"a\"")) ==
          "s.json: beta: expected a number");
  REQUIRE(err("[1]") == "s.json: (file): expected one JSON object");
}

TEST_CASE("scenario files: one-line errors", "[sim][report]") {
  REQUIRE(scenario_error("k7 = 10.0", "k7 = 10.0\nk8 = 1").find(": control.k8: unknown key") !=
          std::string::npos);
  REQUIRE(scenario_error("k7 = 10.0\n", "\n").find(": control.k7: missing key") !=
          std::string::npos);
  REQUIRE(scenario_error("eps_g = 0.01", "eps_g = nan").find(": control.eps_g: must be finite") !=
          std::string::npos);
  REQUIRE(
      scenario_error("eps_g = 0.01", "eps_g = \"x\"").find(": control.eps_g: expected a number") !=
      std::string::npos);
  REQUIRE(scenario_error("step1 = 24", "step1 = 23").find(": control.step1: must be 22 or 24") !=
          std::string::npos);
  REQUIRE(scenario_error("W_g = [1.0, 0.01, 0.01]", "W_g = [1.0, -0.01, 0.01]")
              .find(": control.W_g: must be positive definite") != std::string::npos);
  REQUIRE(scenario_error("t_end = 70.0", "t_end = 80.0").find(": t_end: beyond the chart") !=
          std::string::npos);
  REQUIRE(
      scenario_error("model = \"physical\"", "model = \"car\"").find(": plant.model: expected") !=
      std::string::npos);
}
