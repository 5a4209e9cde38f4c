// Placeholder until issue 6 fills this subcommand.
#include "cli/command.hpp"

void register_simulate(CLI::App& app) {
  skateproof::cli::register_placeholder(app, "simulate", "Run the closed loop of Sec. V and write CSV and plots", 6);
}
