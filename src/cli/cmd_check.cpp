// Placeholder until issue 8 fills this subcommand.
#include "cli/command.hpp"

void register_check(CLI::App& app) {
  skateproof::cli::register_placeholder(app, "check",
                                        "CI gate that verifies or certifies parameter sets", 8);
}
