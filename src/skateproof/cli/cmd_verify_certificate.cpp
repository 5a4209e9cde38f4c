// `skateproof verify-certificate FILE [--params PARAMS.toml]`: the independent checker
//(docs/certificate.md). Exit 0 valid, 1 invalid (first reason: which box, which
// check), 2 unreadable or bad usage.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "skateproof/checker/verify.hpp"
#include "skateproof/cli/command.hpp"
#include "skateproof/io/decimal.hpp"

namespace {
// "a", "a and b", "a, b and c".
std::string listing(const std::vector<std::string>& parts) {
  std::string s;
  for (std::size_t i = 0; i < parts.size(); ++i)
    s += (i == 0 ? "" : i + 1 == parts.size() ? " and " : ", ") + parts[i];
  return s;
}
}  // namespace

void register_verify_certificate(CLI::App& app) {
  struct Opts {
    std::string file, params;
    unsigned threads = 0;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand(
      "verify-certificate",
      "Check a proof certificate independently of the certifier (docs/certificate.md)");
  sub->add_option("FILE", o->file, "the certificate")->required();
  sub->add_option("--params", o->params,
                  "also require that the certificate is about this parameter file's values, bit "
                  "for bit, and covers exactly its cases and eta_bar domain (a differing file "
                  "hash alone is only noted)");
  sub->add_option("--threads", o->threads, "worker threads (0: all cores)")
      ->check(skateproof::cli::thread_count());
  skateproof::cli::on_run(sub, [o]() -> int {
    skateproof::checker::VerifyOptions opt;
    opt.params_file = o->params;
    opt.threads = o->threads;
    const auto t0 = std::chrono::steady_clock::now();
    const auto rep = skateproof::checker::verify_certificate_file(o->file, opt);
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (rep.exit_code != 0) {
      std::cerr << o->file << ": " << rep.reason << "\n";
      return rep.exit_code;
    }
    if (!rep.note.empty()) std::cerr << o->file << ": note: " << rep.note << "\n";
    // L exact (hex) and as a decimal rounded down: a lower bound shown must stay one.
    char l[64];
    std::snprintf(l, sizeof l, "%a (%s)", rep.L, skateproof::io::lower(rep.L, 9).c_str());
    std::cout << o->file << ": valid: " << rep.cases << " cases, " << rep.boxes
              << " boxes, |det H_g_bar| >= " << l << " on the whole domain; " << rep.evaluations
              << " evaluations of an alpha box at an eta_bar end (" << rep.bisected_boxes
              << " boxes bisected)";
    // The Appendix constant records (docs/certificate.md), rounded up: upper bounds stay so.
    // The time, of the whole verification, ends the last line.
    if (rep.constants > 0) {
      // Per kind, in the order of ConstantKind: the record count and the claim.
      using skateproof::checker::ConstantKind;
      static constexpr std::pair<ConstantKind, const char*> kClaims[] = {
          {ConstantKind::kKappa24, "kappa of (24) <= "},
          {ConstantKind::kInvHg, "||H_g_bar^-1||_2 <= "},
          {ConstantKind::kFg, "sup |f_g| <= "},
          {ConstantKind::kX4, "sup |x4*| <= "},
          {ConstantKind::kDfDeta, "D = sup |d f_g/d eta_bar| <= "}};
      std::vector<std::string> records, claims;
      for (const auto& [kind, claim] : kClaims) {
        const auto& s = rep.of(kind);
        if (s.records == 0) continue;
        records.push_back(std::to_string(s.records) + " " +
                          skateproof::checker::constant_kind_name(kind));
        claims.push_back(claim + skateproof::io::upper(s.upper, 9));
      }
      std::cout << "\n"
                << o->file << ": valid: " << listing(records) << " records, " << rep.constant_boxes
                << " boxes, " << listing(claims) << " over their cases and eta_bar ranges; "
                << rep.constant_evaluations << " evaluations (" << rep.constant_bisected
                << " boxes bisected)";
    }
    std::cout << ", " << secs << " s\n";
    return 0;
  });
}
