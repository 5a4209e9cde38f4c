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
#include <string>
#include <vector>

namespace skateproof::cli {

/// The exit code the chosen subcommand returned.
int& exit_code();

/// Sets `sub`'s callback to run `body` and record its exit code.
void on_run(CLI::App* sub, std::function<int()> body);

/// The exit-code contract, shown at the foot of every --help.
extern const char* const kExitCodes;

/// A real number in [lo, hi], or (lo, hi] when lo_open: the message names the range the
/// option accepts, e.g. "must be > 0 and <= 1, got 0".
CLI::Validator real_in(double lo, double hi, bool lo_open = false);

/// A whole number in [lo, hi], read as written (no wrap-around of "-1" into an unsigned).
CLI::Validator whole_in(long long lo, long long hi);

/// The worker-thread option's check: 0 (all cores) to 4096.
CLI::Validator thread_count();

/// A box budget (--max-boxes): a whole number from 1 to 10^12 (a box costs some 100 bytes, so
/// no run gets near the top; a wrapped "-5" or 2^64 + 1 is refused, not read modulo 2^64).
CLI::Validator box_budget();

/// A time budget in seconds of wall time (--max-seconds): > 0 and <= 10^9 (some 30 years), so
/// NaN, a negative or an infinite budget is refused.
CLI::Validator seconds_budget();

/// The subcommand nearest to a mistyped one (edit distance at most 3), or "".
std::string nearest_name(const std::string& typed, const std::vector<std::string>& names);

/// Checks an output file option (--junit, --certificate, --json FILE) before any work: its
/// folder must already exist (a mistyped folder is bad input, not created) and be writable,
/// and the path must not be a folder. Throws InputError `PATH: OPTION: problem`.
void check_output_file(const std::string& path, const std::string& option);

/// The line every command prints, on stderr, for each file or folder it wrote:
/// "wrote PATH (what)". stdout stays the result alone (a JSON object stays parseable).
void say_wrote(const std::string& path, const std::string& what);

/// For a command line CLI11 refused: when an argument `--name[=value]` is no option of the
/// chosen subcommand (or of the program), the line "skateproof CMD: unknown option '--name';
/// did you mean '--nearest'? (skateproof help CMD)"; "" when every long option is known.
std::string unknown_option_hint(CLI::App& app, int argc, char** argv);

}  // namespace skateproof::cli
