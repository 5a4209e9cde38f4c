#include "skateproof/sim/campaign/predict.hpp"

#include <cmath>
#include <limits>

#include "skateproof/appendix/constants.hpp"
#include "skateproof/certify/certify.hpp"
#include "skateproof/io/toml_check.hpp"

namespace skateproof::campaign {

namespace {

using tomlcheck::fail;
constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

Predicted predicted_from(const bounds::BoundsResult& r, bool nominal) {
  namespace bn = boost::numeric;
  Predicted p;
  p.regime = r.proven ? "proven" : "outside";
  p.factor = bn::lower(r.factor);
  p.upper = {bn::upper(r.limsup_x4), bn::upper(r.limsup_x5), kInf, kInf};
  p.claimed = {nominal, nominal, false, false};
  if (r.proven) {
    p.upper[2] = bn::upper(r.limsup_z_g);
    p.upper[3] = bn::upper(r.limsup_g_fg);  // |g̃| ≤ |z_g| + sup|f_g| (15)
    p.claimed[2] = p.claimed[3] = nominal;
  }
  return p;
}

Predicted predict(const Campaign& c, int threads) {
  Predicted none;
  none.upper.fill(kInf);
  if (c.bounds_path.empty()) return none;
  const bounds::BoundsInput in = bounds::load_bounds_input(c.bounds_path);
  certify::CertifyOptions co;
  co.constants = true;
  co.threads = threads;
  const certify::CertifyResult cr = certify::certify(c.params, co);
  if (cr.verdict != certify::Verdict::kCertified)
    fail(c.source, "params",
         std::string("hypothesis 1 of Prop. 4.1 is ") + certify::to_string(cr.verdict) +
             " for " + c.params_path + ": no Appendix bounds");
  const bounds::CertifiedConstants k = certify::appendix_constants(cr, c.params);
  return predicted_from(bounds::compute(k, in), c.nominal());
}

bool exceeds(double observed, double upper) {
  return observed > upper + kSlackRel * upper + kSlackAbs;
}

bool violates(const RunRecord& r, const Predicted& p) {
  for (std::size_t q = 0; q < kQuantities; ++q) {
    if (!p.claimed[q]) continue;
    if (r.status == RunStatus::kNonFinite) return true;
    if (r.status == RunStatus::kOk && exceeds(r.observed[q], p.upper[q])) return true;
  }
  return false;
}

}  // namespace skateproof::campaign
