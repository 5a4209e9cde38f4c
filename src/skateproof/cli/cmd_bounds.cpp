// `skateproof bounds PARAMS.toml --reference BOUNDS.toml`: the Appendix's sharp constants,
// the regime verdict κ|ε5| < 1 and the predicted limsups, rigorous (proofs/appendix-bounds.md).
// Exit codes: 0 when the bounds were computed, whatever the regime; with --require-proven, 1
// when the regime is not "proven". 2 bad input; when `certify` does not certify hypothesis 1,
// its code (1 violated, 3 undecided): no constants, no bound.
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

#include <tbb/global_control.h>

#include "skateproof/appendix/bounds.hpp"
#include "skateproof/certify/certify.hpp"
#include "skateproof/cli/bounds_json.hpp"
#include "skateproof/cli/command.hpp"
#include "skateproof/cli/file_kind.hpp"
#include "skateproof/io/decimal.hpp"
#include "skateproof/io/files.hpp"

namespace {

using namespace skateproof;

// A supremum as "<= upper (attained >= lower at (α1, α2, η̄), case)": both rounded outward.
std::string sup_text(const appendix::Supremum& s) {
  return "<= " + io::upper(s.upper) + "  (>= " + io::lower(s.attained) + " attained)";
}

void print_human(const bounds::BoundsResult& r, const bounds::BoundsInput& in,
                 const model::Params& p, std::ostream& os) {
  const auto& rc = in.reference;
  os << "Appendix bounds for " << p.source << " with class " << in.source << "\n";
  if (!in.description.empty()) os << "  " << in.description << "\n";
  os << "  reference class: |u_r| <= " << io::upper(rc.u_r_max)
     << ", |u_r3| <= " << io::upper(rc.u_r3_max) << ", |eta_bar| <= " << io::upper(rc.eta_bar_max)
     << ", |eta_bar_dot| <= " << io::upper(rc.eta_bar_dot_max) << "\n"
     << "  step-1 control (" << in.gains.step1 << "), eps5 = " << io::shortest(p.transverse.eps5)
     << ", eps6 = " << io::shortest(p.transverse.eps6) << "\n\n";
  const auto& k = r.kappa;
  os << "Regime: " << r.reason << "\n"
     << "  kappa (coupling coefficient of (" << r.step1
     << "), sup over alpha, |eta_bar| <= " << io::upper(r.eta_max) << ", all cases):\n"
     << "    upper " << io::upper(k.upper, 7) << ", attained " << io::lower(k.attained, 7)
     << " at alpha = (" << io::nearest(k.at[0], 5) << ", " << io::nearest(k.at[1], 5)
     << "), eta_bar = " << io::nearest(k.at[2], 5) << ", mu = " << k.mu
     << ", sign = " << (k.eps_sign > 0 ? "+" : "-") << "\n";
  if (r.kappa_used != k.upper)
    os << "    TEST HOOK: the bounds below use kappa = " << io::upper(r.kappa_used, 7) << "\n";
  os << "  eps5_bar = 1/kappa >= " << io::lower(r.eps5_bar_lower)
     << " (the condition involves |eps5| only; eps6 sets the size of the bounds)\n\n"
     << "Suprema (upper bound, and a value proven at a point):\n"
     << "  ||H_g_bar^-1||_2     " << sup_text(r.inv_Hg) << "\n"
     << "  |A_g H_g_bar e1|     " << sup_text(r.sigma1) << "\n"
     << "  |f_12|               " << sup_text(r.f12) << "\n"
     << "  |df_g/d eta_bar|     " << sup_text(r.dfg_deta) << "\n"
     << "  |x4*|                " << sup_text(r.x4_star) << "\n"
     << "  |f_g|                " << sup_text(r.f_g) << "\n";
  if (r.step1 == 24)
    os << "  q0 (sec. 6)          " << sup_text(r.q0) << "\n"
       << "  beta1 (sec. 6)       " << sup_text(r.beta1) << "\n"
       << "  beta0 (sec. 6)       " << sup_text(r.beta0) << "\n";
  else
    os << "  rho22 (sec. 7)       " << sup_text(r.rho22) << "\n";
  os << "  lambda_min(sym K_g) >= " << io::lower(r.lambda_min.lower())
     << ", eps_h <= " << io::upper(r.eps_h.upper()) << "\n\n"
     << "Predicted limsups (upper bounds):\n"
     << "  |x4~| <= " << io::upper(r.limsup_x4) << "   (49'): |eps5|, an identity of step 2\n"
     << "  |x5~| <= " << io::upper(r.limsup_x5) << "   (49'): sup|h2 + x4* h3|\n";
  if (r.regime == bounds::Regime::kProven) {
    const bounds::Relaxation rl = r.relax(r.limsup_x4, r.limsup_x5);
    os << "  |z_g| <= " << io::upper(r.limsup_z_g) << "   (sec. 8: a = " << io::lower(rl.a)
       << ", b1 = " << io::upper(rl.b1) << ", b0 = " << io::upper(rl.b0) << ")\n"
       << "  |g~|  <= " << io::upper(r.limsup_g) << "   (|z_g| + sup|f_g|)\n"
       << "  relaxation rate of |z_g| above its bound >= " << io::lower(r.relaxation_rate_lower)
       << "\n\n"
       << "Finite window [t1, t] after the last switch (delta = |z_xi(t1)|, lambda_xi = "
          "lambda_min(sym K_xi)):\n"
       << "  |x4~(t)| <= |eps5| + delta e^{-lambda_xi (t - t1)}\n"
       << "  |x5~(t)| <= " << io::upper(r.limsup_x5) << " + " << io::upper(r.x5_zxi_gain())
       << " delta e^{-lambda_xi (t - t1)}\n"
       << "  |z_g(t)| <= B + (|z_g(t1)| - B)+ e^{-a (t - t1)}, with a, B at X4 = |eps5| + delta,\n"
       << "             X5 = " << io::upper(r.limsup_x5) << " + " << io::upper(r.x5_zxi_gain())
       << " delta; |g~(t)| <= that + " << io::upper(r.f_g.upper) << "\n";
  } else {
    os << "  |z_g|, |g~|: no bound (the small-gain condition is not proven)\n";
  }
  os << "boxes: " << r.boxes << "\n";
}

}  // namespace

void register_bounds(CLI::App& app) {
  struct Opts {
    std::string params, reference;
    std::string certificate;
    double certificate_slack = 1e-3;
    bool json = false, require_proven = false;
    std::uint64_t max_boxes = 400'000;
    int threads = 0;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand(
      "bounds", "Rigorous Appendix constants (kappa, eps5_bar), regime and predicted limsups");
  sub->add_option("PARAMS", o->params, "parameter set (TOML, docs/formats.md)")->required();
  sub->add_option("--reference", o->reference,
                  "reference class and step-1 gains (TOML, e.g. data/bounds/*.toml)")
      ->required();
  sub->add_flag("--json", o->json, "print a JSON object");
  sub->add_flag("--require-proven", o->require_proven, "exit 1 when the regime is not proven");
  sub->add_option("--certificate", o->certificate,
                  "write a proof certificate (docs/certificate.md): det H_g_bar's cases, "
                  "the question (class and gains) and a record of every supremum the limsups use, "
                  "for verify-certificate");
  sub->add_option("--certificate-slack", o->certificate_slack,
                  "relative amount by which kappa's box bounds are raised, so that the "
                  "independent checker confirms them (det's bounds: 1e-9, as certify)")
      ->check(skateproof::cli::real_in(0.0, 0.5));
  sub->add_option("--max-boxes", o->max_boxes, "box budget per case and supremum")
      ->check(skateproof::cli::box_budget());
  sub->add_option("--threads", o->threads, "worker threads (0: all cores)")
      ->check(skateproof::cli::thread_count());
  cli::on_run(sub, [o]() {
    cli::expect_kind(o->params, cli::FileKind::kParams);
    cli::expect_kind(o->reference, cli::FileKind::kBounds);
    const model::Params p = model::load_params(o->params);
    const bounds::BoundsInput in = bounds::load_bounds_input(o->reference);
    if (!o->certificate.empty()) cli::check_output_file(o->certificate, "--certificate");
    certify::CertifyOptions co;
    co.threads = o->threads;
    std::optional<tbb::global_control> gc;
    if (o->threads > 0) gc.emplace(tbb::global_control::max_allowed_parallelism, o->threads);
    bounds::Options bo;
    bo.max_boxes = o->max_boxes;
    bo.keep_record_leaves = !o->certificate.empty();
    const bounds::CertifiedBounds cb = bounds::certify_then_compute(p, in, co, bo);
    const certify::CertifyResult& cr = cb.certified;
    if (!cb.bounds) {
      std::cerr << "bounds: hypothesis 1 of Prop. 4.1 is " << certify::to_string(cr.verdict)
                << " for " << p.source << " (run `skateproof certify`): no Appendix constants\n";
      return certify::exit_code(cr.verdict);
    }
    const bounds::BoundsResult& r = *cb.bounds;
    std::string wrote;  // said after the result, as every command does
    if (!o->certificate.empty()) {
      // Hypothesis 1's cases as certify writes them (slack 1e-9), then the question and a
      // record of every supremum the limsups use.
      bounds::AppendixRecords ks;
      try {
        ks = bounds::certificate_records(r, in, o->certificate_slack);
      } catch (const std::invalid_argument& e) {
        std::cerr << "bounds: " << e.what() << ", so no certificate was written to "
                  << o->certificate << "\n";
        return 3;
      }
      bounds::write_certificate(o->certificate, p, io::read_file(o->params), cr, 1e-9, &ks);
      wrote = "certificate, " + std::to_string(cr.cases.size()) + " cases and " +
              std::to_string(ks.records.size()) + " Appendix records";
    }
    if (o->json) {
      nlohmann::json j = bounds::to_json(r, in);
      j["params"] = p.source;
      std::cout << j.dump(2) << "\n";
    } else {
      print_human(r, in, p, std::cout);
    }
    if (!wrote.empty()) cli::say_wrote(o->certificate, wrote);
    return (o->require_proven && r.regime != bounds::Regime::kProven) ? 1 : 0;
  });
}
