#include "skateproof/campaign/predict.hpp"

#include <cmath>
#include <limits>

#include "skateproof/certify/certify.hpp"
#include "skateproof/io/toml_check.hpp"

namespace skateproof::campaign {

namespace {

using tomlcheck::fail;
constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

Predicted predicted_from(const bounds::BoundsResult& r, bool nominal, double lambda_xi) {
  Predicted p;
  p.regime = r.regime;
  p.reason = r.reason;
  p.kappa_upper = r.kappa_used;
  p.kappa_attained = r.kappa.attained;
  p.kappa_eps5_upper = r.kappa_eps5_upper;
  p.lambda_xi = lambda_xi;
  p.sharp = r;
  p.upper = {r.limsup_x4, r.limsup_x5, kInf, kInf};
  const bool claim = nominal && lambda_xi > 0;
  p.claimed = {claim, claim, false, false};
  if (r.regime == bounds::Regime::kProven) {
    p.upper[2] = r.limsup_z_g;
    p.upper[3] = r.limsup_g;  // |g̃| ≤ |z_g| + sup|f_g| (15)
    p.claimed[2] = p.claimed[3] = claim;
  }
  return p;
}

Predicted predict(const Campaign& c, int threads, double kappa_scale) {
  Predicted none;
  none.upper.fill(kInf);
  none.lambda_xi = c.lambda_xi;
  if (c.bounds_path.empty()) return none;
  const bounds::BoundsInput in = bounds::load_bounds_input(c.bounds_path);
  certify::CertifyOptions co;
  co.threads = threads;
  bounds::Options bo;
  bo.kappa_scale = kappa_scale;
  const bounds::CertifiedBounds cb = bounds::certify_then_compute(c.params, in, co, bo);
  if (!cb.bounds)
    fail(c.source, "params",
         std::string("hypothesis 1 of Prop. 4.1 is ") + certify::to_string(cb.certified.verdict) +
             " for " + c.params_path + ": no Appendix bounds");
  return predicted_from(*cb.bounds, c.nominal(), c.lambda_xi);
}

WindowBound window_bound(const Predicted& p, double delta, double z_g_t1) {
  WindowBound w;
  if (!p.sharp) return w;
  const bounds::BoundsResult& r = *p.sharp;
  w.any = true;
  w.claimed = p.claimed;
  w.delta = delta;
  w.z_g_t1 = z_g_t1;
  w.lambda_xi = p.lambda_xi;
  w.x4 = r.limsup_x4;
  w.x5 = r.limsup_x5;
  w.c5 = r.x5_zxi_gain();
  w.f_g = r.f_g.upper;
  if (r.regime == bounds::Regime::kProven) {
    const double X4 = (Interval(r.limsup_x4) + Interval(delta)).upper();
    const double X5 = (Interval(r.limsup_x5) + Interval(w.c5) * Interval(delta)).upper();
    const bounds::Relaxation rl = r.relax(X4, X5);
    w.z_claim = rl.exists;
    w.a = rl.a;
    w.B = rl.B;
  }
  return w;
}

bool violates(const RunRecord& r, const Predicted& p) {
  for (std::size_t q = 0; q < kQuantities; ++q) {
    if (!p.claimed[q]) continue;
    if (r.status == RunStatus::kNonFinite) return true;
    if (r.status == RunStatus::kOk && (r.window_violations >> q & 1u)) return true;
  }
  return false;
}

bool checked_on(const RunRecord& r, const Predicted& p, std::size_t q) {
  return !p.claimed[q] || r.status != RunStatus::kOk || !std::isnan(r.window_ratio[q]);
}

bool unresolved_on(const RunRecord& r, const Predicted& p, std::size_t q) {
  return p.claimed[q] && r.status == RunStatus::kOk && r.verdict[q] == Verdict::kUnresolved;
}

}  // namespace skateproof::campaign
