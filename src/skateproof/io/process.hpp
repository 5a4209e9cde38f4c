#pragma once
/// Running external programs (gnuplot) with an argument vector: no shell ever sees a user
/// string, so no path or title can be interpreted as a command.
#include <string>
#include <vector>

namespace skateproof::io {

/// Runs argv[0] (looked up in PATH) with the arguments argv[1..], in directory cwd (empty:
/// the current one), standard input, output and error redirected to /dev/null. Returns the
/// exit code, or -1 when the program cannot be started or ends on a signal.
int run_program(const std::vector<std::string>& argv, const std::string& cwd = "");

/// Whether gnuplot can be run.
bool gnuplot_available();

/// The best PNG terminal this gnuplot has: "pngcairo" when it exists, else "png".
std::string gnuplot_png_terminal();

/// Runs `gnuplot SCRIPT` in dir; true when it exits 0.
bool run_gnuplot(const std::string& dir, const std::string& script);

}  // namespace skateproof::io
