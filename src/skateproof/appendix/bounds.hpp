#pragma once
/// `bounds`: the Appendix of Morin & Samson 2018 with sharp constants (derivation:
/// proofs/appendix-bounds.md). The small-gain condition is κ|ε5| < 1, κ the attained
/// supremum of the coupling coefficient of step 1 over (α, η̄) and the cases (§4, §7); the
/// limsups of |x̃4|, |x̃5|, |z_g|, |g̃| follow from the lower-order terms (§6) and the
/// comparison lemma (§8). Every supremum is a proven upper bound from the interval branch and
/// bound (appendix/suprema.hpp), printed next to a value proven at a point; every derived
/// quantity is evaluated in interval arithmetic at those bounds (each formula is monotone in
/// them), and box budgets, never seconds, bound the work, so the results are reproducible.
/// The bounds file is read by control/bounds_file.hpp, the JSON written by cli/bounds_json.hpp.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "skateproof/appendix/suprema.hpp"
#include "skateproof/certify/certify.hpp"
#include "skateproof/control/bounds_file.hpp"
#include "skateproof/scalar/interval.hpp"

namespace skateproof::bounds {

struct Options {
  std::uint64_t max_boxes = 400'000;  // per case and supremum
  double kappa_tolerance = 0.005;     // wanted relative gap of κ's bounds
  double tolerance = 0.05;            // of the other suprema (sizes of the bounds only)
  /// Test hook: the κ used by the bounds is κ_upper · kappa_scale (a deliberately wrong bound
  /// when ≠ 1, which the campaigns must catch). 1 in every real use.
  double kappa_scale = 1.0;
  /// Keep κ's and ‖H̄_g⁻¹‖'s partitions per case (Supremum::leaves) for the certificate's
  /// constant records.
  bool keep_record_leaves = false;
};

/// The small-gain inequality |z| d|z|/dt ≤ −a|z|² + b1|z| + b0 for |x̃4| ≤ X4, |x̃5| ≤ X5
/// (§6–§8), and B, the positive root of −a r² + b1 r + b0 (upper ends; a lower end).
struct Relaxation {
  bool exists = false;  // κ X4 < 1 proven
  double a = 0, b1 = 0, b0 = 0, B = 0;
};

/// The Appendix's verdict: proven (κ|ε5| < 1 is proven, so the small-gain step applies),
/// outside (κ|ε5| ≥ 1 at a verified point: it does not), undecided (neither is proven).
enum class Regime { kProven, kOutside, kUndecided };

/// "proven", "outside", "undecided": the words of every output (JSON, runs.rec, summaries).
inline const char* to_string(Regime r) {
  switch (r) {
    case Regime::kProven:
      return "proven";
    case Regime::kOutside:
      return "outside";
    default:
      return "undecided";
  }
}

/// to_string's inverse; nullopt for any other word.
inline std::optional<Regime> regime_from_string(std::string_view s) {
  for (Regime r : {Regime::kProven, Regime::kOutside, Regime::kUndecided})
    if (s == to_string(r)) return r;
  return std::nullopt;
}

struct BoundsResult {
  Regime regime = Regime::kUndecided;
  std::string reason;  // e.g. "kappa |eps5| <= 0.405 < 1"
  int step1 = 24;
  double eta_max = 0;  // κ and the suprema are over |η̄| ≤ eta_max
  appendix::Supremum kappa, inv_Hg, sigma1, f12, dfg_deta, x4_star, f_g, beta1, beta0, q0, rho22,
      x5;
  double kappa_used = 0;       // κ_upper (× kappa_scale under the test hook)
  Interval lambda_min;         // lower end: λ_min(S(K_g)) (Gershgorin)
  Interval K_norm;             // upper end: ‖K_g‖₂ ≤ sqrt(‖K_g‖₁‖K_g‖∞)
  Interval eps5, eps6, eps_h;  // |ε5|, |ε6|, ε_h = max|h| (closed form, upper end)
  double kappa_eps5_upper = 0, kappa_eps5_attained = 0;
  double eps5_bar_lower = 0;   // 1/κ_upper, rounded down: κ|ε5| < 1 for |ε5| < this
  double sqrt_eps_g_half = 0;  // √ε_g/2, upper (24)
  double limsup_x4 = 0, limsup_x5 = 0, limsup_z_g = 0, limsup_g = 0;  // upper; z_g, g̃: ∞
                                                                      // unless proven
  double relaxation_rate_lower = 0;                                   // a = λ(1 − κ|ε5|)
  std::uint64_t boxes = 0;

  /// The coefficients of §8 at |x̃4| ≤ X4, |x̃5| ≤ X5 (X4 ≥ |ε5|, X5 ≥ limsup_x5).
  Relaxation relax(double X4, double X5) const;
  /// sqrt(1 + ε6² + X²), X = sup|x4*|: |x̃5 − (h2 + x4* h3)| ≤ this · |z_ξ| (44).
  double x5_zxi_gain() const;
};

/// Requires hypothesis 1 certified (`cr` from certify); throws
/// InputError (reference_class.eta_bar_max) when the class leaves the certified domain, and
/// (control.K_g / control.W_g) when the gains are not usable.
BoundsResult compute(const model::Params& p, const certify::CertifyResult& cr,
                     const BoundsInput& in, const Options& o = {});

/// "Certify, then compute the bounds", the one route of `bounds`, `check`'s regime gate, the
/// campaign prediction and bench_bounds: hypothesis 1 by certify, then compute() (the suprema
/// over the class's η̄ range) when every case is certified. `co` gives the threads and budgets.
struct CertifiedBounds {
  certify::CertifyResult certified;
  std::optional<BoundsResult> bounds;  // when certified.verdict is kCertified
};
CertifiedBounds certify_then_compute(const model::Params& p, const BoundsInput& in,
                                     certify::CertifyOptions co, const Options& o = {});

/// The certificate's Appendix section (docs/certificate.md): the question (the class and
/// gains of `in`, the range |η̄| ≤ E of `r`) and, per kind and then per case, one record of
/// each supremum the limsups use and `bounds` prints. Controller (24): kappa24 (κ's α
/// partition, the η̄-end reduction), then the 3-D partitions of α × [−E, E] of inv_hg
/// (‖H̄_g⁻¹‖_F), f_g, x4_star, dfg_deta, f12, sigma1, q0, beta1 and beta0. Controller (22)
/// (K_g = diag(k, k, k3), §7; the question's W_g = I and eps_g = 0): kappa22 (3-D: κ22 has no
/// η̄-end reduction), inv_hg, f_g, x4_star, dfg_deta, f12, sigma1 and rho22. All from compute
/// with Options::keep_record_leaves. Every box claims its record's largest proven box bound
/// raised by the relative `slack`, rounded up (still proven on every box; room for the
/// independent checker).
/// Throws std::invalid_argument (why none can be written) for a κ of (24) found without the
/// η̄-end reduction, partitions not kept, or a search stopped by its box budget.
struct AppendixRecords {
  AppendixQuestion question;
  std::vector<ConstantCertificate> records;
};
AppendixRecords certificate_records(const BoundsResult& r, const BoundsInput& in, double slack);

/// The one assembly of a certificate file (docs/certificate.md), for `certify --certificate`
/// and `bounds --certificate`: hypothesis 1's cases of the certified `cr`, each box bound
/// weakened by the relative `case_slack` (certify::certificate_cases), and, when `appendix` is
/// given, its question and records. Written whole or not at all (certify::write_certificate).
void write_certificate(const std::string& path, const model::Params& params,
                       const std::string& params_file_text, const certify::CertifyResult& cr,
                       double case_slack, const AppendixRecords* appendix = nullptr);

}  // namespace skateproof::bounds
