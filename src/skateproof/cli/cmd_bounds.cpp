// `skateproof bounds PARAMS.toml --reference BOUNDS.toml`: the Appendix's constants and
// predicted limsups, rigorous (issue 7, part 1; proofs/appendix-bounds.md).
// Exit codes: 0 when the bounds were computed, whatever the regime ("regime" says whether
// ε_h < ε̄_h is proven); with --require-proven, 1 when it is not. 2 bad input; when `certify`
// does not certify hypothesis 1, its code (1 violated, 3 undecided): no constants, no bound.
#include <algorithm>
#include <cstdio>
#include <iostream>

#include "skateproof/appendix/constants.hpp"
#include "skateproof/certify/certify.hpp"
#include "skateproof/cli/command.hpp"
#include "skateproof/appendix/bounds.hpp"

namespace {

using namespace skateproof;

std::string g(double x) {
  char b[64];
  std::snprintf(b, sizeof b, "%.6g", x);
  return b;
}

void print_human(const bounds::BoundsResult& r, const bounds::CertifiedConstants& k,
                 const bounds::BoundsInput& in, const Params& p, std::ostream& os) {
  namespace bn = boost::numeric;
  const auto& rc = in.reference;
  os << "Appendix bounds for " << p.source << " with class " << in.source << "\n";
  if (!in.description.empty()) os << "  " << in.description << "\n";
  os << "  reference class: |u_r| <= " << g(rc.u_r_max) << ", |u_r3| <= " << g(rc.u_r3_max)
     << ", |eta_bar| <= " << g(rc.eta_bar_max) << ", |eta_bar_dot| <= " << g(rc.eta_bar_dot_max)
     << "\n  step-1 control (" << in.gains.step1 << ")\n\n"
     << "Certified constants (certify): eps_f <= " << g(k.eps_f) << ", sup|f_g| <= "
     << g(k.f_g_sup) << ", eps_h <= " << g(k.eps_h) << ",\n  sup||H_g_bar^-1|| <= "
     << g(k.inv_Hg_norm) << ", sup||d f_g/d eta_bar|| <= " << g(k.dfg_deta_norm) << "\n\n"
     << "Derived (proven upper bounds unless marked):\n"
     << "  lambda_min(sym K_g) >= " << g(bn::lower(r.lambda_min)) << ", ||K_g|| <= "
     << g(bn::upper(r.K_norm)) << ", rho_W <= " << g(bn::upper(r.rho_W)) << "\n"
     << "  ||B_g^-1|| <= " << g(bn::upper(r.B_inv)) << "\n"
     << "  (47): |x5*| <= " << g(bn::upper(r.c1)) << " |z_g| + " << g(bn::upper(r.c0))
     << "  =>  c = " << g(bn::upper(r.c)) << "   [c(22) = " << g(bn::upper(r.c_22))
     << ", c(24) = " << g(bn::upper(r.c_24)) << "]\n"
     << "  eps_h_bar = lambda_min/(c(1+eps_f)) >= " << g(bn::lower(r.eps_h_bar)) << "\n"
     << "  eps_h_bar / eps_h >= " << g(bn::lower(r.factor)) << "\n\n"
     << "Regime: "
     << (r.proven ? "PROVEN (eps_h < eps_h_bar)" : "OUTSIDE the proven regime (eps_h >= eps_h_bar "
                                                   "not excluded): no bound on z_g follows")
     << "\n"
     << "  (49) limsup |x4~| <= " << g(bn::upper(r.limsup_x4)) << ", limsup |x5~| <= "
     << g(bn::upper(r.limsup_x5)) << "\n";
  if (r.proven)
    os << "  (50) limsup |z_g| <= " << g(bn::upper(r.limsup_z_g)) << "\n"
       << "  limsup |g~| <= limsup|z_g| + eps_f = " << g(bn::upper(r.limsup_g))
       << "  (with sup|f_g|: " << g(bn::upper(r.limsup_g_fg)) << ")\n";
}

}  // namespace

void register_bounds(CLI::App& app) {
  struct Opts {
    std::string params, reference;
    bool json = false, require_proven = false;
    double max_seconds = 120;
    int threads = 0;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub =
      app.add_subcommand("bounds", "Rigorous Appendix constants (c, eps_h_bar) and predicted limsups");
  sub->add_option("PARAMS", o->params, "parameter set (TOML, DESIGN.md)")->required();
  sub->add_option("--reference", o->reference,
                  "reference class and step-1 gains (TOML, e.g. data/bounds/*.toml)")
      ->required();
  sub->add_flag("--json", o->json, "print a JSON object");
  sub->add_flag("--require-proven", o->require_proven,
                "exit 1 when eps_h < eps_h_bar is not proven");
  sub->add_option("--max-seconds", o->max_seconds, "certify time budget per case")
      ->check(CLI::PositiveNumber);
  sub->add_option("--threads", o->threads, "worker threads (0: all cores)")
      ->check(CLI::NonNegativeNumber);
  cli::on_run(sub, [o]() {
    const Params p = load_params(o->params);
    const bounds::BoundsInput in = bounds::load_bounds_input(o->reference);
    certify::CertifyOptions co;
    co.constants = true;
    co.max_seconds = o->max_seconds;
    co.threads = o->threads;
    const certify::CertifyResult cr = certify::certify(p, co);
    if (cr.verdict != certify::Verdict::kCertified) {
      std::cerr << "bounds: hypothesis 1 of Prop. 4.1 is " << certify::to_string(cr.verdict)
                << " for " << p.source << " (run `skateproof certify`): no Appendix constants\n";
      return certify::exit_code(cr.verdict);
    }
    const bounds::CertifiedConstants k = certify::appendix_constants(cr, p);
    const bounds::BoundsResult r = bounds::compute(k, in);
    if (o->json) {
      nlohmann::json j = bounds::to_json(r, k, in);
      j["params"] = p.source;
      std::cout << j.dump(2) << "\n";
    } else {
      print_human(r, k, in, p, std::cout);
    }
    return (o->require_proven && !r.proven) ? 1 : 0;
  });
}
