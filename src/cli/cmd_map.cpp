// Placeholder until issue 8 fills this subcommand.
#include "cli/command.hpp"

void register_map(CLI::App& app) {
  skateproof::cli::register_placeholder(app, "map", "Certified transversality map of a parameter slice", 8);
}
