// Placeholder until issue 8 fills this subcommand.
#include "cli/command.hpp"

void register_table(CLI::App& app) {
  skateproof::cli::register_placeholder(app, "table", "Table of certified bounds over a parameter grid", 8);
}
