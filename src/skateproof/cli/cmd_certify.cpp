// `skateproof certify PARAMS.toml`: hypotheses 1–2 of Prop. 4.1.
#include <algorithm>
#include <chrono>
#include <iostream>
#include <mutex>
#include <sstream>

#include "skateproof/appendix/bounds.hpp"
#include "skateproof/appendix/domain.hpp"
#include "skateproof/certify/certificate.hpp"
#include "skateproof/certify/certify.hpp"
#include "skateproof/cli/certify_json.hpp"
#include "skateproof/cli/command.hpp"
#include "skateproof/cli/file_kind.hpp"
#include "skateproof/io/decimal.hpp"
#include "skateproof/io/files.hpp"

namespace {

using namespace skateproof;
using namespace skateproof::certify;

// Bounds are shown rounded outward (a lower bound down, an upper bound up); times nearest.
using io::lower;
using io::outward;
using io::upper;
std::string secs(double s, int digits = 3) { return io::nearest(s, digits); }

double max_det(const CertifyResult& r) {
  double m = 0;
  for (const auto& c : r.cases) m = std::max(m, c.max_abs_upper);
  return m;
}

void print_human(const CertifyResult& r, const appendix::DomainSuprema* sup, const model::Params& p,
                 std::ostream& os) {
  const auto& t = p.transverse;
  // Values (parameters, witness points) are shown as the shortest decimal of the exact double,
  // so a printed witness is still a witness.
  const auto v = [](double x) { return io::shortest(x); };
  os << "Parameter set " << p.source << "\n"
     << "  plant       m = " << v(p.plant.m) << " kg, l = " << v(p.plant.l)
     << " m, J = " << v(p.plant.J) << " kg m^2, Jb = " << v(p.plant.Jb) << " kg m^2\n"
     << "  transverse  eps1..eps6 = " << v(t.eps1) << ", " << v(t.eps2) << ", " << v(t.eps3) << ", "
     << v(t.eps4) << ", " << v(t.eps5) << ", " << v(t.eps6) << "; mu in {";
  for (size_t i = 0; i < t.mu.size(); ++i) os << (i ? ", " : "") << t.mu[i];
  os << "}; sign switch " << (t.sign_switch ? "yes" : "no") << "\n"
     << "  domain      alpha in T^2, eta_bar_r in [" << v(p.domain.eta_lo) << ", "
     << v(p.domain.eta_hi) << "]\n"
     << "  condition (38): " << (r.condition_38 ? "satisfied" : "NOT satisfied")
     << " (sufficient, not necessary: the search below decides)\n\n"
     << "Hypothesis 1 of Prop. 4.1: det H_g_bar(alpha, eta_bar) != 0 (19)\n";
  for (const auto& c : r.cases) {
    os << "  mu=" << c.mu << " (eps1, eps3) = (" << v(c.eps_sign * t.eps1) << ", "
       << v(c.eps_sign * t.eps3) << "): ";
    switch (c.verdict) {
      case Verdict::kCertified:
        os << "certified, det " << (c.sign > 0 ? "> 0" : "< 0") << ", min |det| in "
           << outward(c.min_abs_lower, c.min_abs_upper) << ", gap "
           << upper(100 * (c.min_abs_upper - c.min_abs_lower) / c.min_abs_upper, 2) << " %";
        break;
      case Verdict::kViolated:
        os << "VIOLATED: det > 0 at (" << v(c.witness->positive[0]) << ", "
           << v(c.witness->positive[1]) << ", " << v(c.witness->positive[2]) << "), det < 0 at ("
           << v(c.witness->negative[0]) << ", " << v(c.witness->negative[1]) << ", "
           << v(c.witness->negative[2]) << ")";
        break;
      default:
        os << "undecided: " << undecided_reason(c, kBudgetFlags) << " (" << c.remaining_boxes
           << " boxes unresolved; smallest |det| proven at a point <= " << upper(c.min_abs_upper)
           << ")";
    }
    os << "  [" << c.boxes << " boxes, " << secs(c.seconds) << " s";
    // Symmetry S (transverse/symmetry.hpp): this case's suprema were not searched again.
    if (r.max_det && c.max_det_by_symmetry) os << "; suprema by symmetry";
    os << "]\n";
  }
  // The identity's value and proven sign; the sign stands where the enclosure touches 0
  // (eps5 eps6 underflows binary64).
  os << "\nHypothesis 2: det H_xi(beta) = eps5 eps6 / 2 "
     << (r.det_Hxi_sign > 0   ? "> 0"
         : r.det_Hxi_sign < 0 ? "< 0"
                              : "= 0")
     << " for all beta (Lemma det_H_xi_const), in " << outward(r.det_Hxi_lower, r.det_Hxi_upper, 9);
  if (r.det_Hxi_sign != 0 && !(r.det_Hxi_lower > 0 || r.det_Hxi_upper < 0))
    os << " (underflows binary64; the sign is that of eps5 eps6, exactly)";
  os << "; cross-check over beta: " << outward(r.det_Hxi_search_lower, r.det_Hxi_search_upper, 9)
     << "\n";
  if (sup) {
    // appendix/domain.hpp: the code of `bounds`, over this file's domain (not a class range).
    os << "\nAppendix constants over the certified domain (alpha in T^2, eta_bar_r in ["
       << v(sup->eta_lo) << ", " << v(sup->eta_hi) << "]; proven upper bounds):\n"
       << "  eps_f = max(sup |f_g|, sup |x4*|) <= " << upper(sup->eps_f_upper())
       << "   eps_h = max |h| <= " << upper(sup->eps_h.upper())
       << "   max |det H_g_bar| <= " << upper(max_det(r)) << "\n"
       << "  sup ||H_g_bar^-1||_2 <= sup ||H_g_bar^-1||_F <= " << upper(sup->inv_Hg.upper)
       << "   sup |d f_g / d eta_bar| <= " << upper(sup->dfg_deta.upper) << "\n";
  }
  double L = 1e300;
  for (const auto& c : r.cases) L = std::min(L, c.min_abs_lower);
  os << "\nVerdict: " << to_string(r.verdict);
  if (r.verdict == Verdict::kCertified) os << " (margin: |det H_g_bar| >= " << lower(L) << ")";
  os << "  [" << r.boxes << " boxes, " << secs(r.seconds) << " s]\n";
}

}  // namespace

void register_certify(CLI::App& app) {
  struct Opts {
    std::string file, certificate;
    bool json = false, skip_suprema = false;
    double tolerance = 0.01, max_seconds = 120;
    std::uint64_t max_boxes = 5'000'000;
    int threads = 0;
    std::string form = "best";
    double certificate_slack = 1e-9;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand(
      "certify", "Prove or refute hypotheses 1-2 of Prop. 4.1 (det H_g_bar, det H_xi != 0)");
  sub->add_option("PARAMS", o->file, "parameter set (TOML, docs/formats.md)")->required();
  sub->add_flag("--json", o->json, "print the JSON object of docs/formats-outputs.md");
  sub->add_option("--tolerance", o->tolerance, "wanted relative gap (U - L)/U")
      ->check(skateproof::cli::real_in(1e-9, 1.0));
  sub->add_option("--max-boxes", o->max_boxes, "box budget per case")
      ->check(skateproof::cli::box_budget());
  sub->add_option("--max-seconds", o->max_seconds, "time budget per case, in seconds of wall time")
      ->check(skateproof::cli::seconds_budget());
  sub->add_option("--threads", o->threads, "worker threads (0: all cores)")
      ->check(skateproof::cli::thread_count());
  sub->add_option("--form", o->form, "enclosure: natural, mean-value, best or taylor2")
      ->check(CLI::IsMember({"natural", "mean-value", "best", "taylor2"}));
  sub->add_flag("--no-constants", o->skip_suprema,
                "skip the Appendix suprema over the domain and max |det H_g_bar|");
  sub->add_option("--certificate", o->certificate,
                  "write a proof certificate (docs/certificate.md) when certified");
  sub->add_option("--certificate-slack", o->certificate_slack,
                  "relative amount by which certificate bounds are weakened, so that the "
                  "independent checker (a looser enclosure) can confirm them")
      ->check(skateproof::cli::real_in(0.0, 0.5));
  cli::on_run(sub, [o]() {
    cli::expect_kind(o->file, cli::FileKind::kParams);
    const model::Params p = model::load_params(o->file);
    if (!o->certificate.empty()) cli::check_output_file(o->certificate, "--certificate");
    CertifyOptions co;
    co.tolerance = o->tolerance;
    co.max_boxes = o->max_boxes;
    co.max_seconds = o->max_seconds;
    co.threads = o->threads;
    co.max_det = !o->skip_suprema;
    co.form = o->form == "natural"      ? bnb::Form::kNatural
              : o->form == "mean-value" ? bnb::Form::kMeanValue
              : o->form == "taylor2"    ? bnb::Form::kTaylor2
                                        : bnb::Form::kBest;
    const auto t0 = std::chrono::steady_clock::now();
    std::mutex mu;
    co.progress = [&](std::size_t done, std::size_t total) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (s < 1.0) return;
      std::lock_guard<std::mutex> lock(mu);
      std::cerr << "certify: " << done << "/" << total << " cases done, " << secs(s, 2) << " s\n";
    };
    const appendix::CertifiedDomain cd = appendix::certify_with_suprema(p, co, !o->skip_suprema);
    const CertifyResult& r = cd.certified;
    const appendix::DomainSuprema* sup = cd.suprema ? &*cd.suprema : nullptr;
    if (!o->certificate.empty()) {
      if (r.verdict != Verdict::kCertified) {
        std::cerr << "certify: not certified, so no certificate was written to " << o->certificate
                  << "\n";
      } else {
        bounds::write_certificate(o->certificate, p, io::read_file(o->file), r,
                                  o->certificate_slack);
        cli::say_wrote(o->certificate, "certificate, " + std::to_string(r.cases.size()) + " cases");
      }
    }
    if (o->json)
      std::cout << to_json(r, sup, p).dump(2) << "\n";
    else
      print_human(r, sup, p, std::cout);
    return exit_code(r.verdict);
  });
}
