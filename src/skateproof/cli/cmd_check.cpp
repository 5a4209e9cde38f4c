// `skateproof check PARAMS... [--junit FILE]`: the CI gate (skateproof/gate/gate.hpp).
// Exit: 0 all pass, 1 some set violated (or below its margin, or its certificate is invalid),
// 3 some set undecided (or interrupted), 2 bad input (takes precedence: the gate cannot judge that
// file).
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "skateproof/cli/command.hpp"
#include "skateproof/cli/progress.hpp"
#include "skateproof/gate/gate.hpp"
#include "skateproof/io/decimal.hpp"
#include "skateproof/io/junit.hpp"

void register_check(CLI::App& app) {
  struct Opts {
    std::vector<std::string> files;
    std::string junit, cert_dir, reference;
    bool certify_only = false;
    skateproof::gate::Budget budget;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand(
      "check",
      "CI gate: verify each set's committed certificate if current, else certify; "
      "fail on a violation, a margin below [gate] min_margin, or (with [gate] appendix = "
      "\"proven\") a set outside the proven Appendix regime");
  sub->add_option("PARAMS", o->files, "parameter sets (TOML, docs/formats.md)")->required();
  sub->add_option("--junit", o->junit, "also write a JUnit XML report to this file");
  sub->add_option("--certificates", o->cert_dir,
                  "look for <stem>.cert here (default: proofs/certificates beside data/params)");
  sub->add_flag("--certify", o->certify_only, "ignore committed certificates; certify every set");
  sub->add_option("--reference", o->reference,
                  "the bounds reference of the regime gate of sets with [gate] appendix = "
                  "\"proven\" (instead of their [gate] reference)");
  sub->add_option("--max-boxes", o->budget.max_boxes,
                  "box budget per case where a set is certified (as certify)")
      ->check(skateproof::cli::box_budget());
  sub->add_option("--max-seconds", o->budget.max_seconds,
                  "time budget per case where a set is certified, in seconds of wall time")
      ->check(skateproof::cli::seconds_budget());
  skateproof::cli::on_run(sub, [o]() -> int {
    std::vector<skateproof::gate::Outcome> outs;
    // Each verdict line is printed as it is reached (the progress). Ctrl-C stops after the
    // file in hand: the verdicts so far are kept, in the JUnit report too, and the exit is 3.
    const skateproof::cli::InterruptGuard ctrl_c;
    for (const auto& f : o->files) {
      if (ctrl_c.interrupted()) break;
      outs.push_back(
          skateproof::gate::check_one(f, o->cert_dir, o->certify_only, o->reference, o->budget));
      // A verdict (ok, FAIL, UNDECIDED) is the result: stdout. Bad input is a diagnostic:
      // stderr, one line.
      (outs.back().code == 2 ? std::cerr : std::cout) << outs.back().message << "\n";
    }
    if (!o->junit.empty()) {
      std::vector<skateproof::io::JUnitCase> cases;
      for (const auto& x : outs) {
        cases.push_back({x.file, x.code, x.message, x.seconds, {}});
        // κ|ε5| of the regime gate, rounded up (an upper bound stays one).
        if (x.kappa_eps5_upper)
          cases.back().properties.emplace_back("kappa_eps5_upper",
                                               skateproof::io::upper(*x.kappa_eps5_upper, 6));
      }
      skateproof::io::write_junit(o->junit, "skateproof check", "skateproof.check", cases);
    }
    if (outs.size() < o->files.size()) {
      std::cerr << "skateproof check: interrupted after " << outs.size() << " of "
                << o->files.size() << " files\n";
      const int c = skateproof::gate::exit_code(outs);
      return c == 0 ? 3 : c;  // incomplete, unless a verdict already says more
    }
    return skateproof::gate::exit_code(outs);
  });
}
