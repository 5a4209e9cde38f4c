// Placeholder until issue 3 fills this subcommand.
#include "cli/command.hpp"

void register_certify(CLI::App& app) {
  skateproof::cli::register_placeholder(app, "certify", "Certify det H_g bar and det H_xi", 3);
}
