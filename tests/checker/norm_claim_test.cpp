// The 3-D norm engine's bisection (checker/kappa.cpp, NormClaim): a half of a bisected box
// first tries the mean-value form with the gradient enclosure of the box it came from. That
// enclosure is valid over every sub-box, so a claim is still confirmed only where it holds:
// a claim just under a point value inside a box is never confirmed (a half confirmed with a
// wrong inherited gradient, say none, would confirm it), and one a little above the largest
// sampled value is confirmed after bisecting (so the inherited test runs). Small: < 1 s.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <array>
#include <string>

#include "skateproof/checker/det_closed.hpp"
#include "skateproof/checker/kappa.hpp"
#include "skateproof/model/params.hpp"

namespace {

using namespace skateproof;

const std::string kSrc = SKATEPROOF_SOURCE_DIR;

}  // namespace

TEST_CASE("norm claims: a bisected box is confirmed only where the claim holds", "[checker]") {
  const model::Params p = model::load_params(kSrc + "/data/params/proven-regime.toml");
  const auto& t = p.transverse;
  const checker::CaseParams cp{t.eps1, t.eps2, t.eps3, t.eps4, 0, 1, -0.89, 0.89};
  // A box of the size the certificate's boxes have; the case's det sign, and a floor L of
  // sign·det H̄_g on the box proven by the checker's det engine (the norm claims divide by
  // sign·N ≥ L).
  checker::UnitBox box;
  box.lo = {0.25, 0.375, 0.5};
  box.hi = {0.3125, 0.4375, 1.0};
  const checker::DetClosed det(cp);
  const auto d0 = det.at_unit_point({0.28, 0.4, 0.75});
  const int sign = d0[0] > 0 ? 1 : -1;
  const double L = 0.25 * std::min(std::abs(d0[0]), std::abs(d0[1]));
  REQUIRE(det.confirm(box, sign, L, 30, 1 << 16).confirmed);
  checker::ClassConsts cc;
  cc.u_r_max = 1.6, cc.u_r3_max = 1.05, cc.eta_bar_dot_max = 0.65, cc.K_norm = 3.0;
  using NK = checker::NormKind;
  for (NK kind : {NK::kBeta1, NK::kSigma1, NK::kInvHg, NK::kFg}) {
    INFO("kind " << static_cast<int>(kind));
    const checker::NormClaim claim(kind, cp, sign, L, cc);
    // The largest lower bound of the norm on an 8³ grid of the box, its faces included (the
    // grid's inner points are not dyadic: no bisection centre falls on one).
    double top = 0;
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 8; ++j)
        for (int l = 0; l < 8; ++l) {
          const std::array<double, 3> u{box.lo[0] + i / 7.0 * (box.hi[0] - box.lo[0]),
                                        box.lo[1] + j / 7.0 * (box.hi[1] - box.lo[1]),
                                        box.lo[2] + l / 7.0 * (box.hi[2] - box.lo[2])};
          top = std::max(top, claim.at_unit_point(u)[0]);
        }
    REQUIRE(top > 0);
    const checker::Confirmation low = claim.confirm(box, top * (1 - 1e-6), 30, 1 << 16);
    CHECK_FALSE(low.confirmed);
    const checker::Confirmation high = claim.confirm(box, top * 1.02, 30, 1 << 16);
    CHECK(high.confirmed);
    CHECK(high.splits > 0);
  }
}
