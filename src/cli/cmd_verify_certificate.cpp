// Placeholder until issue 4 fills this subcommand.
#include "cli/command.hpp"

void register_verify_certificate(CLI::App& app) {
  skateproof::cli::register_placeholder(app, "verify-certificate", "Check a certificate independently", 4);
}
