#include "skateproof/gate/gate.hpp"

#include <array>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <sstream>

#include "skateproof/appendix/bounds.hpp"
#include "skateproof/certify/certify.hpp"
#include "skateproof/certify/region.hpp"
#include "skateproof/checker/param_values.hpp"
#include "skateproof/checker/reference_values.hpp"
#include "skateproof/checker/verify.hpp"
#include "skateproof/control/bounds_file.hpp"
#include "skateproof/io/decimal.hpp"
#include "skateproof/io/files.hpp"
#include "skateproof/io/hash.hpp"
#include "skateproof/model/params.hpp"

namespace skateproof::gate {
namespace {

namespace fs = std::filesystem;

// `check` certifies with certify's default budgets and names them as `skateproof certify`'s
// flags do (cli/certify_json.hpp), the words its reports have always used.
const certify::BudgetNames kCertifyFlags{"--max-boxes", "--max-seconds"};

// Lower and upper bounds as shown: rounded outward; values (points, inputs) exactly.
std::string lo(double x) { return io::lower(x, 6); }
std::string up(double x) { return io::upper(x, 6); }
std::string g(double x) { return io::shortest(x); }  // a value (parameter), exact

// A witness point: the shortest decimal of each exact double, so it is still a witness.
std::string point(const std::array<double, 3>& p) {
  const auto v = [](double x) { return io::shortest(x); };
  return "(alpha1, alpha2, eta_bar) = (" + v(p[0]) + ", " + v(p[1]) + ", " + v(p[2]) + ")";
}

bool read_text(const std::string& path, std::string& out) {
  try {
    out = io::read_file(path);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

// proofs/certificates/<stem>.cert beside data/params/<stem>.toml, or in --certificates DIR.
std::string certificate_for(const std::string& params_path, const std::string& dir) {
  const fs::path p(params_path);
  if (!dir.empty()) return (fs::path(dir) / (p.stem().string() + ".cert")).string();
  const fs::path parent = fs::absolute(p).parent_path();
  if (parent.filename() != "params" || parent.parent_path().filename() != "data") return {};
  const fs::path cert = parent.parent_path().parent_path() / "proofs" / "certificates" /
                        (p.stem().string() + ".cert");
  // Shown relative to the working directory when it lies below it (no machine path in output).
  std::error_code ec;
  const fs::path rel = fs::relative(cert, fs::current_path(ec), ec);
  return !ec && !rel.empty() && *rel.begin() != ".." ? rel.string() : cert.string();
}

// The certificate's recorded params_file_fnv1a64 (proofs/FORMAT.md, line 3), or 0.
std::uint64_t recorded_file_hash(const std::string& cert_text) {
  std::istringstream in(cert_text);
  std::string line;
  for (int i = 0; i < 8 && std::getline(in, line); ++i) {
    const std::string key = "params_file_fnv1a64 ";
    if (line.rfind(key, 0) == 0) {
      try {
        return std::stoull(line.substr(key.size()), nullptr, 16);
      } catch (const std::exception&) {
        return 0;
      }
    }
  }
  return 0;
}

}  // namespace

Outcome check_one(const std::string& file, const std::string& cert_dir, bool certify_only,
                  const std::string& reference, const Budget& budget) {
  certify::CertifyOptions co;
  co.max_boxes = budget.max_boxes;
  co.max_seconds = budget.max_seconds;
  Outcome out{file, 0, {}, 0, std::nullopt};
  const auto t0 = std::chrono::steady_clock::now();
  auto done = [&](int code, std::string msg) {
    out.code = code;
    out.message = std::move(msg);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  };
  model::Params p;
  try {
    p = model::load_params(file);
  } catch (const InputError& e) {
    return done(2, e.what());
  }
  const std::string margin =
      p.min_margin > 0 ? " (min_margin " + g(p.min_margin) + ")" : std::string();
  // The regime gate's bounds reference, read before any work (bad input is exit 2 at once).
  const std::string ref = reference.empty() ? p.gate_reference : reference;
  std::optional<bounds::BoundsInput> gate_in;
  if (p.gate_appendix_proven) {
    if (ref.empty())
      return done(2, file +
                         ": gate.appendix: \"proven\" needs a bounds reference ([gate] "
                         "reference, or check --reference)");
    try {
      gate_in = bounds::load_bounds_input(ref);
    } catch (const InputError& e) {
      return done(2, e.what());
    }
  }
  // The regime verdict of computed bounds: pass, or FAIL (outside) / UNDECIDED, with κ|ε5|.
  auto regime_of = [&](const bounds::BoundsResult& b, const std::string& ok_line) {
    out.kappa_eps5_upper = b.kappa_eps5_upper;
    const std::string what = "Appendix regime for " + ref + ": " + b.reason;
    switch (b.regime) {
      case bounds::Regime::kProven:
        return done(0, ok_line + "; " + what + " (computed now)");
      case bounds::Regime::kOutside:
        return done(1, file + ": FAIL: outside the proven " + what);
      default:
        return done(3, file + ": UNDECIDED: " + what);
    }
  };
  // Transversality for every η̄, μ and sign of (ε1, ε3) by the exact region when its interval
  // evaluation is decisive; the margin L still comes from the certificate or the branch and
  // bound, and a not-transverse set still gets the branch and bound's witness when it finds one.
  const certify::RegionVerdict region = certify::region_verdict(
      p.transverse.eps1, p.transverse.eps2, p.transverse.eps3, p.transverse.eps4);
  const bool thm_yes = region == certify::RegionVerdict::kTransverse;
  const bool thm_no = region == certify::RegionVerdict::kNotTransverse;
  const std::string by_theorem =
      thm_yes ? std::string("transverse by ") + certify::kRegionTheorem + ", " : std::string();

  // A current committed certificate: verify it independently.
  const std::string cert = certify_only ? std::string() : certificate_for(file, cert_dir);
  std::string cert_text, params_text, note;
  const bool have_cert = !cert.empty() && fs::is_regular_file(cert) && read_text(cert, cert_text);
  const bool current = have_cert && read_text(file, params_text) &&
                       recorded_file_hash(cert_text) == io::fnv1a64(params_text);
  if (have_cert && !current) note = "; certificate " + cert + " is stale (made from another file)";
  if (current && !thm_no) {
    checker::VerifyOptions vo;
    vo.params_file = file;
    const auto rep = checker::verify_certificate_text(cert_text, vo);
    if (rep.exit_code != 0)
      return done(1, file + ": FAIL: committed certificate " + cert + " is invalid: " + rep.reason);
    if (rep.L < p.min_margin)
      return done(1, file + ": FAIL: certified margin |det H_g_bar| >= " + lo(rep.L) +
                         " is below min_margin " + g(p.min_margin) + " (certificate " + cert + ")");
    const std::string ok = file + ": ok: " + by_theorem + "certificate " + cert + " verified, " +
                           std::to_string(rep.cases) + " cases, |det H_g_bar| >= " + lo(rep.L) +
                           margin + (rep.note.empty() ? std::string() : "; " + rep.note);
    if (!gate_in) return done(0, ok);
    // The certificate's re-verified records decide when they answer this reference's question
    // and prove the regime; otherwise the bounds are computed (they may say outside).
    if (rep.constants > 0) {
      bool same = false;
      try {
        same = !checker::question_differs(rep.question, checker::read_reference_values(ref), ref);
      } catch (const checker::ParamsFileError& e) {
        return done(2, e.what());
      }
      if (same && rep.limsups.proven) {
        out.kappa_eps5_upper = rep.limsups.kappa_eps5_upper;
        return done(0, ok + "; Appendix regime for " + ref + ": proven: kappa |eps5| <= " +
                           io::upper(rep.limsups.kappa_eps5_upper, 4) +
                           " < 1 (the certificate's records, re-verified)");
      }
    }
    bounds::CertifiedBounds cb;
    try {
      cb = bounds::certify_then_compute(p, *gate_in, co);
    } catch (const InputError& e) {
      return done(2, e.what());
    }
    if (!cb.bounds)
      return done(3, file + ": UNDECIDED: hypothesis 1 is " +
                         certify::to_string(cb.certified.verdict) +
                         " when certified now, so no Appendix bounds for " + ref);
    return regime_of(*cb.bounds, ok);
  }

  std::optional<bounds::BoundsResult> gate_bounds;
  certify::CertifyResult r;
  if (gate_in) {
    try {
      bounds::CertifiedBounds cb = bounds::certify_then_compute(p, *gate_in, co);
      r = std::move(cb.certified);
      gate_bounds = std::move(cb.bounds);
    } catch (const InputError& e) {
      return done(2, e.what());
    }
  } else {
    r = certify::certify(p, co);
  }
  const auto& t = p.transverse;
  double L = 1e300;
  for (const auto& c : r.cases) {
    const std::string cs = "case mu=" + std::to_string(c.mu) + " (eps1, eps3) = (" +
                           g(c.eps_sign * t.eps1) + ", " + g(c.eps_sign * t.eps3) + ")";
    if (c.verdict == certify::Verdict::kViolated && c.witness)
      return done(1,
                  file + ": FAIL: transversality violated (19), " +
                      (thm_no ? std::string("not transverse by ") + certify::kRegionTheorem + ", "
                              : std::string()) +
                      cs + ": det H_g_bar > 0 at " + point(c.witness->positive) + ", < 0 at " +
                      point(c.witness->negative));
    if (thm_no)
      return done(1, file + ": FAIL: not transverse by " + certify::kRegionTheorem +
                         " ((eps3/eps1, eps4/(eps1 eps2)) outside the region; " + cs +
                         ": no witness found by the branch and bound)");
    if (c.verdict == certify::Verdict::kUndecided)
      return done(3, file + ": UNDECIDED: " + by_theorem + cs +
                         " not decided: " + certify::undecided_reason(c, kCertifyFlags) + " (" +
                         std::to_string(c.remaining_boxes) + " boxes unresolved)");
    if (c.min_abs_lower < L) L = c.min_abs_lower;
    if (c.min_abs_lower < p.min_margin)
      return done(1, file + ": FAIL: " + cs +
                         ": certified margin |det H_g_bar| >= " + lo(c.min_abs_lower) +
                         " is below min_margin " + g(p.min_margin) + " (smallest |det| found " +
                         up(c.min_abs_upper) + " at " + point(c.U_point) + ")");
  }
  // Hypothesis 2 of Proposition 4.1 asks det H_xi != 0, of either sign: det H_xi = eps5 eps6 / 2
  // (Lemma det_H_xi_const), whose sign certify proves from those of eps5 and eps6, also where the
  // product underflows binary64 and its enclosure reaches 0: the same test as certify's verdict.
  if (r.det_Hxi_sign == 0)
    return done(1, file + ": FAIL: det H_xi = eps5 eps6 / 2 = 0 (hypothesis 2 of Prop. 4.1)");
  const std::string ok = file + ": ok: " + by_theorem + "certified now (" +
                         std::to_string(r.cases.size()) + " cases), |det H_g_bar| >= " + lo(L) +
                         margin + note;
  if (!gate_bounds) return done(0, ok);
  return regime_of(*gate_bounds, ok);
}

int exit_code(const std::vector<Outcome>& outs) {
  bool bad = false, fail = false, undecided = false;
  for (const auto& x : outs) {
    bad = bad || x.code == 2;
    fail = fail || x.code == 1;
    undecided = undecided || x.code == 3;
  }
  return bad ? 2 : fail ? 1 : undecided ? 3 : 0;
}

}  // namespace skateproof::gate
