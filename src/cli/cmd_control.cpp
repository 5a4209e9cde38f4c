// Placeholder until issue 6 fills this subcommand.
#include "cli/command.hpp"

void register_control(CLI::App& app) {
  skateproof::cli::register_placeholder(app, "control", "Evaluate the controller at one state", 6);
}
