/// `skateproof control SCENARIO.toml --state STATE.json`: the controller at one
/// closed-loop state, every intermediate quantity as one JSON object (DESIGN.md).
#include <cmath>
#include <iostream>
#include <string>

#include "skateproof/cli/command.hpp"
#include "skateproof/cli/file_kind.hpp"
#include "skateproof/io/files.hpp"
#include "skateproof/sim/report.hpp"
#include "skateproof/sim/scenario.hpp"

void register_control(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("control", "Evaluate the controller at one state (JSON)");
  auto scenario = std::make_shared<std::string>();
  auto state = std::make_shared<std::string>();
  sub->add_option("scenario", *scenario, "scenario TOML file")->required();
  sub->add_option("--state", *state, "closed-loop state JSON file")->required();
  skateproof::cli::on_run(sub, [scenario, state]() -> int {
    using namespace skateproof;
    cli::expect_kind(*scenario, cli::FileKind::kScenario);
    const sim::Scenario sc = sim::load_scenario(*scenario);
    const sim::ControlQuery q =
        sim::parse_control_query(*state, io::read_file(*state, sim::kMaxStateBytes));
    const nlohmann::ordered_json report = sim::control_report(sc, q);
    std::cout << report.dump(2) << "\n";  // non-finite numbers print as null
    // A non-finite quantity is never a success (DESIGN.md exit 3: no result): the state is
    // outside where the controller's formulas evaluate in doubles (e.g. a huge eta_bar).
    std::string bad;
    auto scan = [&bad](const auto& self, const nlohmann::ordered_json& j,
                       const std::string& at) -> void {
      if (!bad.empty()) return;
      if (j.is_number_float() && !std::isfinite(j.get<double>())) bad = at;
      if (j.is_array())
        for (std::size_t i = 0; i < j.size(); ++i)
          self(self, j[i], at + "[" + std::to_string(i) + "]");
      if (j.is_object())
        for (const auto& [k, v] : j.items()) self(self, v, at.empty() ? k : at + "." + k);
    };
    scan(scan, report, "");
    if (!bad.empty()) {
      std::cerr << *state << ": (state): " << bad
                << " is not finite at this state; the controller gives no result here\n";
      return 3;
    }
    return 0;
  });
}
