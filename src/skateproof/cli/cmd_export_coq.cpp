// `skateproof export-coq PARAMS.toml [--out DIR] [--certificate FILE]`: writes the
// Coq development of proofs/README.md, "Kernel-checked in Coq".
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "skateproof/cli/command.hpp"
#include "skateproof/io/files.hpp"
#include "skateproof/coq/export.hpp"

void register_export_coq(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "export-coq",
      "Write a Coq development proving det H_g_bar bounded away from 0 (18)-(19), "
      "(35)-(37), and det H_xi = eps5 eps6 / 2 (39)");
  struct Opts {
    std::string params, out, certificate;
    int level = 2;
    double margin = 0.995;
  };
  auto o = std::make_shared<Opts>();
  sub->add_option("PARAMS", o->params, "parameter file (TOML)")->required();
  sub->add_option("--out", o->out, "output directory (default proofs/coq/<stem of PARAMS>)");
  sub->add_option("--certificate", o->certificate,
                  "certificate (docs/certificate.md): its signs and L; its partition coarsened");
  sub->add_option("--level", o->level,
                  "pieces: a 2^level x 2^level grid of [0, 2pi]^2 per end of eta (at most, "
                  "with --certificate)")
      ->check(skateproof::cli::whole_in(0, 8));
  sub->add_option("--margin", o->margin,
                  "L = margin x (certificate's L or sampled min |det|), rounded down to 3 digits")
      ->check(skateproof::cli::real_in(0.5, 1.0));
  skateproof::cli::on_run(sub, [o]() -> int {
    const skateproof::model::Params p = skateproof::model::load_params(o->params);
    const std::string text = skateproof::io::read_file(o->params);
    const std::string stem = std::filesystem::path(o->params).stem().string();
    const std::string dir = o->out.empty() ? "proofs/coq/" + stem : o->out;
    skateproof::io::prepare_output_dir(dir);  // before any work
    const auto cases =
        o->certificate.empty()
            ? skateproof::coq_cases_sampled(p, o->level, o->margin)
            : skateproof::coq_cases_from_certificate(p, text, o->certificate, o->level, o->margin);
    skateproof::write_coq_development(dir, skateproof::coq_development(p, text, stem, cases));
    std::cout << "wrote " << dir << " (" << cases.size() << " cases)\n";
    return 0;
  });
}
