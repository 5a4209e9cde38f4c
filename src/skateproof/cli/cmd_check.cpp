// `skateproof check PARAMS... [--junit FILE]`: the CI gate (skateproof/gate/gate.hpp).
// Exit: 0 all pass, 1 some set violated (or below its margin, or its certificate is invalid),
// 3 some set undecided, 2 bad input (takes precedence: the gate cannot judge that file).
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "skateproof/cli/command.hpp"
#include "skateproof/gate/gate.hpp"
#include "skateproof/io/junit.hpp"

void register_check(CLI::App& app) {
  struct Opts {
    std::vector<std::string> files;
    std::string junit, cert_dir;
    bool certify_only = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand(
      "check",
      "CI gate: verify each set's committed certificate if current, else certify; "
      "fail on a violation or a margin below [gate] min_margin");
  sub->add_option("PARAMS", o->files, "parameter sets (TOML, DESIGN.md)")->required();
  sub->add_option("--junit", o->junit, "also write a JUnit XML report to this file");
  sub->add_option("--certificates", o->cert_dir,
                  "look for <stem>.cert here (default: proofs/certificates beside data/params)");
  sub->add_flag("--certify", o->certify_only, "ignore committed certificates; certify every set");
  skateproof::cli::on_run(sub, [o]() -> int {
    std::vector<skateproof::gate::Outcome> outs;
    for (const auto& f : o->files) {
      outs.push_back(skateproof::gate::check_one(f, o->cert_dir, o->certify_only));
      // A verdict (ok, FAIL, UNDECIDED) is the result: stdout. Bad input is a diagnostic:
      // stderr, one line.
      (outs.back().code == 2 ? std::cerr : std::cout) << outs.back().message << "\n";
    }
    if (!o->junit.empty()) {
      std::vector<skateproof::io::JUnitCase> cases;
      for (const auto& x : outs) cases.push_back({x.file, x.code, x.message, x.seconds});
      skateproof::io::write_junit(o->junit, "skateproof check", "skateproof.check", cases);
    }
    return skateproof::gate::exit_code(outs);
  });
}
