// certify's Appendix constants (appendix/domain.hpp): the suprema over the certified domain
// lie above sampled maxima of every case, the symmetries S and M change them by no more than
// the search's tolerance (and are not used on an asymmetric η̄ range), and they are the same
// suprema as the `bounds` route's (appendix/bounds.hpp) over the same domain: one home.
#include <catch2/catch.hpp>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>

#include "skateproof/appendix/bounds.hpp"
#include "skateproof/appendix/domain.hpp"
#include "skateproof/cli/certify_json.hpp"
#include "skateproof/transverse/first_subsystem.hpp"

using namespace skateproof;

namespace {

constexpr double kPi = 3.141592653589793;

model::Params make_params(double lo, double hi) {
  model::Params p;
  p.source = "test";
  p.plant = {50, 0.3, 0.1, 3};
  p.transverse = {0.15, 2.0, 0.8, 0.64, 0.6, 0.6, {0, 1}, true};
  p.domain = {lo, hi};
  return p;
}

// Largest values over a grid of the whole torus × η̄ range, in double, for one case: |det H̄_g|,
// |f_g|, |x4*|, ‖H̄_g⁻¹‖_F and ‖∂f_g/∂η̄‖ (lower bounds of the suprema, up to rounding).
std::array<double, 5> sampled_max(const transverse::FcParams<double>& p, double lo, double hi,
                                  int n) {
  std::array<double, 5> m{};
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k <= 8; ++k) {
        const auto tv =
            transverse_value(p, 2 * kPi * i / n, 2 * kPi * j / n, lo + (hi - lo) * k / 8);
        const Mat3<double> h = H_g_bar(tv);
        const double v[5] = {std::fabs(h.determinant()), tv.f_g.norm(), std::fabs(tv.x4_star),
                             h.inverse().norm(), tv.df_g_deta.norm()};
        for (int q = 0; q < 5; ++q) m[q] = std::max(m[q], v[q]);
      }
  return m;
}

std::array<double, 5> case_uppers(const appendix::CertifiedDomain& d, std::size_t i) {
  const appendix::DomainSuprema& s = *d.suprema;
  return {d.certified.cases[i].max_abs_upper, s.f_g.case_upper[i], s.x4_star.case_upper[i],
          s.inv_Hg.case_upper[i], s.dfg_deta.case_upper[i]};
}

appendix::CertifiedDomain run(const model::Params& p, bool symmetry) {
  certify::CertifyOptions co;
  co.max_det = true;
  co.use_symmetry = symmetry;
  appendix::DomainOptions o;
  o.use_symmetry = symmetry;
  return appendix::certify_with_suprema(p, co, true, o);
}

}  // namespace

TEST_CASE("domain suprema: above sampled maxima of every case, the same with symmetry or not",
          "[appendix]") {
  // The paper's set: with symmetries S and M (transverse/symmetry.hpp) the (μ, −) cases take
  // (μ, +)'s suprema and μ = 0 is searched on α1 ∈ [0, π]; every case's bounds must still lie
  // above that case's own maxima sampled over the whole torus, and agree with full searches
  // of every case to the search's 1 % tolerance (both are within 1 % of a value attained).
  const model::Params prm = make_params(-1.0, 1.0);
  const appendix::CertifiedDomain with = run(prm, true), without = run(prm, false);
  REQUIRE(with.suprema);
  REQUIRE(without.suprema);
  REQUIRE(with.certified.cases.size() == 4);
  for (std::size_t i = 0; i < 4; ++i) {
    const certify::CaseResult& c = with.certified.cases[i];
    CHECK(c.max_det_by_symmetry == (c.eps_sign < 0));
    CHECK(bool(with.suprema->inv_Hg.case_by_symmetry[i]) == (c.eps_sign < 0));
    CHECK_FALSE(without.certified.cases[i].max_det_by_symmetry);
    CHECK_FALSE(bool(without.suprema->inv_Hg.case_by_symmetry[i]));
    const auto up = case_uppers(with, i), full = case_uppers(without, i);
    const auto smax = sampled_max(
        transverse::FcParams<double>{c.eps_sign * 0.15, 2.0, c.eps_sign * 0.8, 0.64, double(c.mu)},
        -1, 1, 96);
    for (int q = 0; q < 5; ++q) {
      INFO("case " << i << " quantity " << q << ": " << up[q] << " (full search " << full[q]
                   << "), sampled " << smax[q]);
      CHECK(std::isfinite(up[q]));
      CHECK(smax[q] <= up[q] * (1 + 1e-12));
      CHECK(std::fabs(up[q] - full[q]) <= 0.0101 * std::max(up[q], full[q]));
    }
  }
  CHECK(with.suprema->eps_f_upper() == Approx(without.suprema->eps_f_upper()).epsilon(0.0101));
  CHECK(with.suprema->inv_Hg.upper == Approx(without.suprema->inv_Hg.upper).epsilon(0.0101));
}

TEST_CASE("domain suprema: no symmetry is used on an asymmetric eta_bar range", "[appendix]") {
  // S and M map η̄ to −η̄: on [−0.5, 1] every case is searched on the whole torus.
  const model::Params prm = make_params(-0.5, 1.0);
  const appendix::CertifiedDomain with = run(prm, true), without = run(prm, false);
  REQUIRE(with.suprema);
  for (std::size_t i = 0; i < with.certified.cases.size(); ++i) {
    CHECK_FALSE(with.certified.cases[i].max_det_by_symmetry);
    CHECK_FALSE(bool(with.suprema->f_g.case_by_symmetry[i]));
    CHECK(case_uppers(with, i) == case_uppers(without, i));
  }
}

TEST_CASE("one home: certify's printed constants are the bounds route's suprema on its domain",
          "[appendix]") {
  // `certify` (appendix::certify_with_suprema over the file's η̄ ∈ [−E, E]) and `bounds` with a
  // class of the same range |η̄| ≤ E (bounds::compute) bound the same four suprema. Without
  // symmetries and with the same budget and tolerance the two routes run the same search, so
  // the upper bounds are equal bit for bit; with symmetries each route's upper bound is still
  // above the other's value proven at a point, and the JSON prints the domain route's numbers.
  const double E = 0.5;
  const model::Params prm = make_params(-E, E);
  const appendix::CertifiedDomain dom = run(prm, false), sym = run(prm, true);
  REQUIRE(dom.suprema);
  bounds::BoundsInput in;
  in.source = "test.toml";
  in.reference = {1.6126, 1.0772, E, 0.655};
  in.gains.step1 = 24;
  for (std::size_t i = 0; i < 3; ++i) {
    in.gains.K_g[i][i] = 1.0;
    in.gains.W_g[i][i] = i == 0 ? 1.0 : 0.01;
  }
  in.gains.eps_g = 0.01;
  bounds::Options bo;
  bo.tolerance = 0.01;  // appendix::DomainOptions' tolerance and budget
  bo.max_boxes = 200'000;
  const bounds::BoundsResult b = bounds::compute(prm, dom.certified, in, bo);
  const std::pair<const appendix::Supremum*, const appendix::Supremum*> pairs[] = {
      {&dom.suprema->f_g, &b.f_g},
      {&dom.suprema->x4_star, &b.x4_star},
      {&dom.suprema->inv_Hg, &b.inv_Hg},
      {&dom.suprema->dfg_deta, &b.dfg_deta}};
  const appendix::Supremum* with_sym[] = {&sym.suprema->f_g, &sym.suprema->x4_star,
                                          &sym.suprema->inv_Hg, &sym.suprema->dfg_deta};
  for (std::size_t q = 0; q < 4; ++q) {
    INFO("quantity " << q);
    CHECK(pairs[q].first->upper == pairs[q].second->upper);
    CHECK(pairs[q].first->attained == pairs[q].second->attained);
    CHECK(with_sym[q]->upper >= pairs[q].second->attained);
    CHECK(pairs[q].second->upper >= with_sym[q]->attained);
  }
  CHECK(dom.suprema->eps_h.upper() == b.eps_h.upper());
  // What `certify --json` prints under `suprema` is exactly the domain route's.
  const nlohmann::json j = certify::to_json(sym.certified, &*sym.suprema, prm);
  CHECK(j["suprema"]["domain"]["eta_bar"][0] == -E);
  CHECK(j["suprema"]["domain"]["eta_bar"][1] == E);
  CHECK(j["suprema"]["inv_Hg_norm"]["upper"] == sym.suprema->inv_Hg.upper);
  CHECK(j["suprema"]["eps_f"]["upper"] == sym.suprema->eps_f_upper());
  CHECK(j["cases"][1]["suprema"]["by_symmetry"] == true);
  CHECK(certify::to_json(sym.certified, nullptr, prm)["suprema"].is_null());
}
