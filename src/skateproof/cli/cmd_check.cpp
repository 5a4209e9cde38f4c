// `skateproof check PARAMS... [--junit FILE] [--json FILE]`: the CI gate
// (skateproof/gate/gate.hpp). Ends with one line "N ok, M FAIL, K undecided, J bad input"; --json
// writes the same as one JSON object (docs/formats-outputs.md#check). Exit: 0 all pass, 1 some set
// violated (or below its margin, or its certificate is invalid), 3 some set undecided (or
// interrupted), 2 bad input (takes precedence: the gate cannot judge that file).
#include <array>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "skateproof/cli/command.hpp"
#include "skateproof/cli/progress.hpp"
#include "skateproof/gate/gate.hpp"
#include "skateproof/io/decimal.hpp"
#include "skateproof/io/files.hpp"
#include "skateproof/io/junit.hpp"

namespace {

// What a gate exit code is called in the summary line and the JSON (0, 1, 3, 2).
const char* verdict_word(int code) {
  switch (code) {
    case 0:
      return "ok";
    case 1:
      return "FAIL";
    case 3:
      return "undecided";
    default:
      return "bad input";
  }
}

// The JSON summary of docs/formats-outputs.md#check.
std::string json_summary(const std::vector<skateproof::gate::Outcome>& outs,
                         const std::array<int, 4>& counts, std::size_t given, int code) {
  nlohmann::ordered_json j;
  j["files"] = nlohmann::ordered_json::array();
  for (const auto& x : outs) {
    nlohmann::ordered_json f;
    f["file"] = x.file;
    f["verdict"] = verdict_word(x.code);
    f["exit"] = x.code;
    f["message"] = x.message;
    f["seconds"] = x.seconds;
    if (x.kappa_eps5_upper) f["kappa_eps5_upper"] = skateproof::io::upper(*x.kappa_eps5_upper, 6);
    j["files"].push_back(f);
  }
  j["ok"] = counts[0];
  j["fail"] = counts[1];
  j["undecided"] = counts[2];
  j["bad_input"] = counts[3];
  j["not_checked"] = given - outs.size();  // Ctrl-C stopped the run before these files
  j["exit"] = code;
  return j.dump(2) + "\n";
}

}  // namespace

void register_check(CLI::App& app) {
  struct Opts {
    std::vector<std::string> files;
    std::string junit, json, cert_dir, reference;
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
  sub->add_option("--json", o->json,
                  "also write the verdicts and the counts as one JSON object to this file");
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
    // The output files before any work: a mistyped folder is exit 2 before any set is judged.
    if (!o->junit.empty()) skateproof::cli::check_output_file(o->junit, "--junit");
    if (!o->json.empty()) skateproof::cli::check_output_file(o->json, "--json");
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
    int code = skateproof::gate::exit_code(outs);
    if (outs.size() < o->files.size()) {
      std::cerr << "skateproof check: interrupted after " << outs.size() << " of "
                << o->files.size() << " files\n";
      if (code == 0) code = 3;  // incomplete, unless a verdict already says more
    }
    std::array<int, 4> counts{};  // ok, FAIL, undecided, bad input
    for (const auto& x : outs) ++counts[x.code == 0 ? 0 : x.code == 1 ? 1 : x.code == 3 ? 2 : 3];
    std::cout << counts[0] << " ok, " << counts[1] << " FAIL, " << counts[2] << " undecided, "
              << counts[3] << " bad input\n";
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
      skateproof::cli::say_wrote(o->junit, "JUnit XML, " + std::to_string(cases.size()) + " cases");
    }
    if (!o->json.empty()) {
      skateproof::io::write_file_atomic(o->json, json_summary(outs, counts, o->files.size(), code));
      skateproof::cli::say_wrote(o->json, "JSON summary");
    }
    return code;
  });
}
