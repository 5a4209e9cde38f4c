// Placeholder until issue 7 fills this subcommand.
#include "cli/command.hpp"

void register_merge(CLI::App& app) {
  skateproof::cli::register_placeholder(app, "merge", "Merge Monte-Carlo shards", 7);
}
