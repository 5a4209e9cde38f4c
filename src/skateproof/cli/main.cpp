/// `skateproof`: one executable, one subcommand per artefact (DESIGN.md).
#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "skateproof/cli/command.hpp"

void register_certify(CLI::App& app);
void register_verify_certificate(CLI::App& app);
void register_export_coq(CLI::App& app);
void register_simulate(CLI::App& app);
void register_control(CLI::App& app);
void register_bounds(CLI::App& app);
void register_montecarlo(CLI::App& app);
void register_merge(CLI::App& app);
void register_table(CLI::App& app);
void register_map(CLI::App& app);
void register_check(CLI::App& app);
void register_design(CLI::App& app);

#ifndef SKATEPROOF_VERSION
#define SKATEPROOF_VERSION "unknown"
#endif

int main(int argc, char** argv) {
  CLI::App app{
      "skateproof: verification suite for Morin & Samson, \"Feedback control of a motorized "
      "skateboard\" (IEEE TAC 2018)",
      "skateproof"};
  app.set_version_flag("--version", std::string("skateproof ") + SKATEPROOF_VERSION);
  app.require_subcommand(1);
  app.footer(
      std::string("skateproof help CMD (or skateproof CMD --help) documents one command.\n\n") +
      skateproof::cli::kExitCodes);
  // Every option's --help line shows its default (subcommands inherit this).
  app.option_defaults()->always_capture_default();
  register_certify(app);
  register_verify_certificate(app);
  register_export_coq(app);
  register_simulate(app);
  register_control(app);
  register_bounds(app);
  register_montecarlo(app);
  register_merge(app);
  register_table(app);
  register_map(app);
  register_check(app);
  register_design(app);
  // A mistyped subcommand: name the nearest one rather than CLI11's "extra arguments".
  std::vector<std::string> names;
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    names.push_back(sub->get_name());
    sub->footer(skateproof::cli::kExitCodes);
  }
  // `skateproof help [CMD]`: the same text as `skateproof [CMD] --help`, on stdout.
  std::vector<char*> args(argv, argv + argc);
  static char help_flag[] = "--help";
  if (argc >= 2 && std::string(argv[1]) == "help") {
    if (argc == 2) {
      std::cout << app.help();
      return 0;
    }
    const std::string cmd = argv[2];
    if (argc > 3 || std::find(names.begin(), names.end(), cmd) == names.end()) {
      const std::string near = argc == 3 ? skateproof::cli::nearest_name(cmd, names) : "";
      std::cerr << "skateproof help: "
                << (argc == 3 ? "unknown subcommand '" + cmd + "'"
                              : std::string("one subcommand at most"))
                << (near.empty() ? "" : "; did you mean '" + near + "'?")
                << " (skateproof help lists them)\n";
      return 2;
    }
    args = {argv[0], argv[2], help_flag};  // parsed below as `skateproof CMD --help`
  }
  // `skateproof` alone: the list of commands (a usage error: exit 2).
  if (argc == 1) {
    std::cerr << app.help();
    return 2;
  }
  if (argc >= 2 && argv[1][0] != '-' && std::string(argv[1]) != "help") {
    if (std::find(names.begin(), names.end(), argv[1]) == names.end()) {
      std::vector<std::string> known = names;
      known.push_back("help");
      const std::string near = skateproof::cli::nearest_name(argv[1], known);
      std::cerr << "skateproof: unknown subcommand '" << argv[1] << "'"
                << (near.empty() ? "" : "; did you mean '" + near + "'?")
                << " (skateproof help lists them)\n";
      return 2;
    }
  }
  try {
    app.parse(static_cast<int>(args.size()), args.data());
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // A mistyped option: name the nearest of the subcommand's own (CLI11 says only that the
    // argument was not expected).
    if (const std::string hint = skateproof::cli::unknown_option_hint(app, argc, argv);
        !hint.empty()) {
      std::cerr << hint << "\n";
      return 2;
    }
    app.exit(e);
    return 2;  // DESIGN.md: bad usage is exit code 2
  }
  return skateproof::cli::exit_code();
}
