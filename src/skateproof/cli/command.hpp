#pragma once
/// How a subcommand plugs into the `skateproof` executable.
///
/// Each subcommand lives in src/skateproof/cli/cmd_<name>.cpp and defines
///   void register_<name>(CLI::App& app);
/// which adds the subcommand with `app.add_subcommand(...)` and sets its callback with
/// `skateproof::cli::on_run(sub, [..]() -> int { ...; return exit_code; })`.
/// The returned value is the process exit code (DESIGN.md: 0 success/certified, 1 a checked
/// property is violated, 2 bad input or usage, 3 undecided). A skateproof::InputError thrown
/// from the callback is printed as its one line and gives exit code 2; any other exception is
/// reported as an internal error with exit code 4 (a bug, never a verdict).
#include <CLI/CLI.hpp>
#include <functional>

namespace skateproof::cli {

/// The exit code the chosen subcommand returned.
int& exit_code();

/// Sets `sub`'s callback to run `body` and record its exit code.
void on_run(CLI::App* sub, std::function<int()> body);

}  // namespace skateproof::cli
