// Placeholder until issue 5 fills this subcommand.
#include "cli/command.hpp"

void register_export_coq(CLI::App& app) {
  skateproof::cli::register_placeholder(app, "export-coq", "Write a Coq development proving the certified claims", 5);
}
