// `skateproof export-coq PARAMS.toml [--out DIR] [--certificate FILE] [--max-boxes N]
// [--max-seconds S]`: writes the
// Coq development of proofs/README.md, "Kernel-checked in Coq", for a set that certify
// certifies; a violated set (exit 1, with certify's verified witness) or an undecided one
// (exit 3, with the reason) gets no development: there is no true theorem to state.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <system_error>

#include "skateproof/certify/certify.hpp"
#include "skateproof/cli/command.hpp"
#include "skateproof/cli/file_kind.hpp"
#include "skateproof/coq/export.hpp"
#include "skateproof/io/decimal.hpp"
#include "skateproof/io/files.hpp"

namespace {

using namespace skateproof;

// certify's budgets, under certify's names for them.
const certify::BudgetNames kBudgets{"--max-boxes", "--max-seconds"};

// Why no development can be written, in one line, or "" when every case is certified.
std::string refusal(const certify::CertifyResult& r, const model::Params& p) {
  const auto v = [](double x) { return io::shortest(x); };  // values exactly: still a witness
  const auto point = [&](const std::array<double, 3>& q) {
    return "(alpha1, alpha2, eta_bar) = (" + v(q[0]) + ", " + v(q[1]) + ", " + v(q[2]) + ")";
  };
  const auto name = [&](const certify::CaseResult& c) {
    return "case mu=" + std::to_string(c.mu) + " (eps1, eps3) = (" +
           v(c.eps_sign * p.transverse.eps1) + ", " + v(c.eps_sign * p.transverse.eps3) + ")";
  };
  for (const auto& c : r.cases)  // a violation first: it is the verdict (exit 1)
    if (c.verdict == certify::Verdict::kViolated && c.witness)
      return "transversality violated (19), " + name(c) + ": det H_g_bar > 0 at " +
             point(c.witness->positive) + ", < 0 at " + point(c.witness->negative) +
             " (each sign verified by an interval evaluation at the point)";
  for (const auto& c : r.cases)
    if (c.verdict == certify::Verdict::kUndecided)
      return "undecided: " + name(c) + " not decided: " + certify::undecided_reason(c, kBudgets);
  if (r.verdict != certify::Verdict::kCertified)
    return "undecided: hypothesis 2, det H_xi = eps5 eps6 / 2 != 0, is not proven";
  return "";
}

// The directories of `dir` that do not exist yet, deepest first: what prepare_output_dir
// creates, and what a refusal removes again so that it leaves nothing behind.
std::vector<std::filesystem::path> missing_dirs(const std::string& dir) {
  std::vector<std::filesystem::path> out;
  std::error_code ec;
  for (std::filesystem::path d = std::filesystem::absolute(dir, ec).lexically_normal();
       !ec && !d.empty() && !std::filesystem::exists(d, ec); d = d.parent_path()) {
    out.push_back(d);
    if (d == d.parent_path()) break;
  }
  return out;
}

}  // namespace

void register_export_coq(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "export-coq",
      "Write a Coq development proving det H_g_bar bounded away from 0 (18)-(19), "
      "(35)-(37), and det H_xi = eps5 eps6 / 2 (39), for a set that certify certifies");
  struct Opts {
    std::string params, out, certificate;
    int level = 2;
    double margin = 0.995;
    certify::CertifyOptions co;  // hypotheses 1 and 2 only: the suprema are not stated in Coq
  };
  auto o = std::make_shared<Opts>();
  sub->add_option("PARAMS", o->params, "parameter file (TOML)")->required();
  sub->add_option("--out", o->out, "output directory (default out/coq/<stem of PARAMS>)");
  sub->add_option("--certificate", o->certificate,
                  "certificate (docs/certificate.md) about exactly PARAMS's values and cases: its "
                  "signs and L; its partition coarsened");
  sub->add_option("--level", o->level,
                  "pieces: a 2^level x 2^level grid of [0, 2pi]^2 per end of eta (at most, "
                  "with --certificate)")
      ->check(skateproof::cli::whole_in(0, 8));
  sub->add_option("--margin", o->margin,
                  "L = margin x (certificate's L or sampled min |det|), rounded down to 3 digits")
      ->check(skateproof::cli::real_in(0.5, 1.0));
  sub->add_option("--max-boxes", o->co.max_boxes,
                  "box budget per case of the certification that must succeed first")
      ->check(skateproof::cli::box_budget());
  sub->add_option("--max-seconds", o->co.max_seconds,
                  "time budget per case of that certification, in seconds of wall time")
      ->check(skateproof::cli::seconds_budget());
  skateproof::cli::on_run(sub, [o]() -> int {
    cli::expect_kind(o->params, cli::FileKind::kParams);
    const model::Params p = model::load_params(o->params);
    const std::string text = io::read_file(o->params);
    const std::string stem = std::filesystem::path(o->params).stem().string();
    const std::string dir = o->out.empty() ? "out/coq/" + stem : o->out;
    const std::vector<std::filesystem::path> created = missing_dirs(dir);
    io::prepare_output_dir(dir);  // before any work
    const auto discard = [&] {    // a refusal leaves no directory behind (each only if empty)
      std::error_code ec;
      for (const auto& d : created) std::filesystem::remove(d, ec);
    };
    // Bad input first (exit 2): a certificate about another file or other cases.
    std::vector<CoqCase> cases;
    try {
      if (!o->certificate.empty())
        cases = coq_cases_from_certificate(p, text, o->certificate, o->level, o->margin);
    } catch (const InputError&) {
      discard();
      throw;
    }
    // Only a set certify certifies has theorems to state (hypotheses 1 and 2, no suprema).
    certify::CertifyOptions co = o->co;
    const certify::CertifyResult r = certify::certify(p, co);
    if (const std::string why = refusal(r, p); !why.empty()) {
      discard();
      std::cerr << o->params << ": export-coq: " << why << "; nothing written to " << dir << "\n";
      return certify::exit_code(r.verdict);
    }
    if (o->certificate.empty()) cases = coq_cases_sampled(p, o->level, o->margin);
    write_coq_development(dir, coq_development(p, text, stem, cases));
    cli::say_wrote(dir, std::to_string(cases.size()) + " cases");
    return 0;
  });
}
