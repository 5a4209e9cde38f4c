// Placeholder until issue 7 fills this subcommand.
#include "cli/command.hpp"

void register_montecarlo(CLI::App& app) {
  skateproof::cli::register_placeholder(app, "montecarlo", "Monte-Carlo campaign against the Appendix bounds", 7);
}
