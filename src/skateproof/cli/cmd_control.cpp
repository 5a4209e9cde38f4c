/// `skateproof control SCENARIO.toml --state STATE.json` (issue 6): the controller at one
/// closed-loop state, every intermediate quantity as one JSON object (DESIGN.md).
#include <iostream>

#include "skateproof/cli/command.hpp"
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
    const Scenario sc = load_scenario(*scenario);
    const ControlQuery q = parse_control_query(*state, io::read_file(*state, kMaxStateBytes));
    std::cout << control_report(sc, q).dump(2) << "\n";
    return 0;
  });
}
