// Placeholder until issue 7 fills this subcommand.
#include "cli/command.hpp"

void register_bounds(CLI::App& app) {
  skateproof::cli::register_placeholder(app, "bounds", "Rigorous Appendix constants and predicted limsups", 7);
}
