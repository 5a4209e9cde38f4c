// `skateproof verify-certificate FILE [--params PARAMS.toml]`: the independent checker
//(docs/certificate.md). Exit 0 valid, 1 invalid (first reason: which box, which
// check), 2 unreadable or bad usage.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "skateproof/checker/verify.hpp"
#include "skateproof/cli/command.hpp"
#include "skateproof/cli/file_kind.hpp"
#include "skateproof/io/decimal.hpp"
#include "skateproof/model/params.hpp"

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
    std::string file, params, reference;
    unsigned threads = 0;
    std::size_t max_evaluations = std::size_t{1} << 24;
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
  sub->add_option("--reference", o->reference,
                  "also require that the Appendix records answer this bounds reference's "
                  "question (class, eta_bar range and step-1 gains, read by the checker), bit for "
                  "bit");
  sub->add_option("--max-evaluations", o->max_evaluations,
                  "total budget of box evaluations; past it the check stops undecided (exit 3)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 40));
  sub->add_option("--threads", o->threads, "worker threads (0: all cores)")
      ->check(skateproof::cli::thread_count());
  skateproof::cli::on_run(sub, [o]() -> int {
    // The parameter file is validated as every other command validates it (model::load_params:
    // plant.J = 0 is bad input, exit 2, the same one line); the checker then reads its values
    // again with its own reader, independently of this one.
    if (!o->params.empty())
      skateproof::cli::expect_kind(o->params, skateproof::cli::FileKind::kParams);
    if (!o->params.empty()) (void)skateproof::model::load_params(o->params);
    skateproof::checker::VerifyOptions opt;
    opt.params_file = o->params;
    opt.reference_file = o->reference;
    opt.max_total_evaluations = o->max_evaluations;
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
      // Per kind (κ first): the record count and the claim.
      using skateproof::checker::ConstantKind;
      using skateproof::io::upper;
      static constexpr std::pair<ConstantKind, const char*> kClaims[] = {
          {ConstantKind::kKappa24, "kappa of (24) <= "},
          {ConstantKind::kKappa22, "kappa of (22) <= "},
          {ConstantKind::kInvHg, "||H_g_bar^-1||_2 <= "},
          {ConstantKind::kFg, "sup |f_g| <= "},
          {ConstantKind::kX4, "sup |x4*| <= "},
          {ConstantKind::kDfDeta, "D = sup |d f_g/d eta_bar| <= "},
          {ConstantKind::kF12, "sup |f_12| <= "},
          {ConstantKind::kSigma1, "sigma1 <= "},
          {ConstantKind::kQ0, "q0 <= "},
          {ConstantKind::kBeta1, "beta1 <= "},
          {ConstantKind::kBeta0, "beta0 <= "},
          {ConstantKind::kRho22, "rho22 <= "}};
      std::vector<std::string> claims;
      std::size_t records = 0;
      for (const auto& [kind, claim] : kClaims) {
        const auto& s = rep.of(kind);
        records += s.records;
        if (s.records > 0) claims.push_back(claim + upper(s.upper, 9));
      }
      const auto& q = rep.question;
      // The question every record answers, as the records state it (and, with --reference,
      // bit for bit the file's).
      std::string gains = "K_g = [";
      for (std::size_t j = 0; j < 9; ++j)
        gains += (j == 0 ? "" : j % 3 == 0 ? "; " : " ") + skateproof::io::shortest(q.K[j]);
      gains += "]";
      if (q.step1 == 24) {  // (22) has no W_g, eps_g (the question holds I and 0)
        gains += ", W_g = [";
        const std::size_t wi[9] = {0, 1, 2, 1, 3, 4, 2, 4, 5};
        for (std::size_t j = 0; j < 9; ++j)
          gains += (j == 0 ? "" : j % 3 == 0 ? "; " : " ") + skateproof::io::shortest(q.W[wi[j]]);
        gains += "], eps_g = " + skateproof::io::shortest(q.eps_g);
      }
      std::cout << "\n"
                << o->file << ": valid: " << records << " Appendix records (" << rep.cases
                << " cases x " << records / std::max<std::size_t>(rep.cases, 1) << " kinds), "
                << rep.constant_boxes << " boxes, " << rep.constant_evaluations << " evaluations ("
                << rep.constant_bisected << " boxes bisected): " << listing(claims) << "\n"
                << o->file << ": question"
                << (rep.reference_bound ? " (= " + o->reference + ", bit for bit)"
                                        : " (as the records state it; --reference binds it)")
                << ": controller (" << q.step1 << "), |eta_bar| <= " << upper(q.eta_hi)
                << ", |u_r| <= " << upper(q.u_r_max) << ", |u_r3| <= " << upper(q.u_r3_max)
                << ", |eta_bar_dot| <= " << upper(q.eta_bar_dot_max) << ", " << gains << "\n";
      // The regime and limsups, recomputed by the checker from the re-verified numbers.
      const auto& ls = rep.limsups;
      std::cout << o->file << ": re-verified: kappa |eps5| <= " << upper(ls.kappa_eps5_upper, 6)
                << (ls.proven ? " < 1: the Appendix regime is proven"
                              : ": not below 1, so the Appendix regime is not proven")
                << " (eps5_bar >= " << skateproof::io::lower(ls.eps5_bar_lower, 6)
                << "); limsup |x4~| <= " << upper(ls.x4, 6) << ", |x5~| <= " << upper(ls.x5, 6);
      if (ls.proven && std::isfinite(ls.z_g))
        std::cout << ", |z_g| <= " << upper(ls.z_g, 6) << ", |g~| <= " << upper(ls.g, 6);
      else
        std::cout << ", |z_g| and |g~|: no bound";
    }
    std::cout << ", " << secs << " s\n";
    return 0;
  });
}
