/// `skateproof`: one executable, one subcommand per artefact (DESIGN.md).
#include <iostream>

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
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;  // DESIGN.md: bad usage is exit code 2
  }
  return skateproof::cli::exit_code();
}
