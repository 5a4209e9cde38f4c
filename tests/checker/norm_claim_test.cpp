// The 3-D norm engine's bisection (checker/kappa.cpp, NormClaim): a half of a bisected box
// first tries the mean-value form with the gradient enclosure of the box it came from. That
// enclosure is valid over every sub-box, so a claim is still confirmed only where it holds:
// a claim just under a point value inside a box is never confirmed (a half confirmed with a
// wrong inherited gradient, say none, would confirm it), and one a little above the largest
// sampled value is confirmed after bisecting (so the inherited test runs). Small: < 1 s.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <array>
#include <limits>
#include <random>
#include <string>

#include "skateproof/checker/ball.hpp"
#include "skateproof/checker/det_closed.hpp"
#include "skateproof/checker/iv.hpp"
#include "skateproof/checker/kappa.hpp"
#include "skateproof/model/params.hpp"

namespace {

using namespace skateproof;

const std::string kSrc = SKATEPROOF_SOURCE_DIR;

// The box, its case and the class the two tests use: a box of the size the certificate's
// boxes have; the case's det sign, and a floor L of sign·det H̄_g on the box proven by the
// checker's det engine (the norm claims divide by sign·N ≥ L).
struct Setup {
  checker::CaseParams cp;
  checker::UnitBox box;
  int sign = 1;
  double L = 0;
  checker::ClassConsts cc;
};

Setup setup() {
  const model::Params p = model::load_params(kSrc + "/data/params/proven-regime.toml");
  const auto& t = p.transverse;
  Setup s{{t.eps1, t.eps2, t.eps3, t.eps4, 0, 1, -0.89, 0.89}, {}, 1, 0, {}};
  s.box.lo = {0.25, 0.375, 0.5};
  s.box.hi = {0.3125, 0.4375, 1.0};
  const checker::DetClosed det(s.cp);
  const auto d0 = det.at_unit_point({0.28, 0.4, 0.75});
  s.sign = d0[0] > 0 ? 1 : -1;
  s.L = 0.25 * std::min(std::abs(d0[0]), std::abs(d0[1]));
  REQUIRE(det.confirm(s.box, s.sign, s.L, 30, 1 << 16).confirmed);
  s.cc.u_r_max = 1.6, s.cc.u_r3_max = 1.05, s.cc.eta_bar_dot_max = 0.65, s.cc.K_norm = 3.0;
  return s;
}

// The largest lower bound of the norm on an 8³ grid of the box, its faces included (the
// grid's inner points are not dyadic: no bisection centre falls on one).
double grid_top(const checker::NormClaim& claim, const checker::UnitBox& box) {
  double top = 0;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      for (int l = 0; l < 8; ++l) {
        const std::array<double, 3> u{box.lo[0] + i / 7.0 * (box.hi[0] - box.lo[0]),
                                      box.lo[1] + j / 7.0 * (box.hi[1] - box.lo[1]),
                                      box.lo[2] + l / 7.0 * (box.hi[2] - box.lo[2])};
        top = std::max(top, claim.at_unit_point(u)[0]);
      }
  return top;
}

}  // namespace

TEST_CASE("norm claims: a bisected box is confirmed only where the claim holds", "[checker]") {
  const Setup s = setup();
  const checker::UnitBox& box = s.box;
  using NK = checker::NormKind;
  for (NK kind : {NK::kBeta1, NK::kSigma1, NK::kInvHg, NK::kFg}) {
    INFO("kind " << static_cast<int>(kind));
    const checker::NormClaim claim(kind, s.cp, s.sign, s.L, s.cc);
    const double top = grid_top(claim, box);
    REQUIRE(top > 0);
    const checker::Confirmation low = claim.confirm(box, top * (1 - 1e-6), 30, 1 << 16);
    CHECK_FALSE(low.confirmed);
    const checker::Confirmation high = claim.confirm(box, top * 1.02, 30, 1 << 16);
    CHECK(high.confirmed);
    CHECK(high.splits > 0);
  }
}

// β1 and β0 confirmed together (NormClaim::confirm_with_beta0, verify.cpp's pairs of the same
// cell): each claim's verdict, evaluations and bisections are the ones it has alone,
// whichever of the two is false (on this box β0 splits across another axis than β1, so the
// two go apart), and only a β1 claim may pair.
TEST_CASE("norm claims: beta1 with beta0 decides each as alone", "[checker]") {
  const Setup s = setup();
  const checker::UnitBox& box = s.box;
  using NK = checker::NormKind;
  const checker::NormClaim b1(NK::kBeta1, s.cp, s.sign, s.L, s.cc),
      b0(NK::kBeta0, s.cp, s.sign, s.L, s.cc);
  const double t1 = grid_top(b1, box), t0 = grid_top(b0, box);
  REQUIRE((t1 > 0 && t0 > 0));
  // (bound1, bound0): both true; β1 false; β0 false; β0 far below its value at a centre.
  const std::array<std::array<double, 2>, 4> claims{{{t1 * 1.02, t0 * 1.02},
                                                     {t1 * (1 - 1e-6), t0 * 1.02},
                                                     {t1 * 1.02, t0 * (1 - 1e-6)},
                                                     {t1 * 1.02, t0 * 0.5}}};
  for (const auto& bd : claims) {
    INFO("bounds " << bd[0] << " " << bd[1]);
    const auto both = b1.confirm_with_beta0(box, bd[0], bd[1], 30, 1 << 16);
    const checker::Confirmation a1 = b1.confirm(box, bd[0], 30, 1 << 16);
    const checker::Confirmation a0 = b0.confirm(box, bd[1], 30, 1 << 16);
    // The same bisection, evaluation by evaluation.
    for (std::size_t i = 0; i < 2; ++i) {
      const checker::Confirmation& a = i == 0 ? a1 : a0;
      CHECK(both[i].confirmed == a.confirmed);
      CHECK(both[i].refuted == a.refuted);
      CHECK(both[i].evaluations == a.evaluations);
      CHECK(both[i].splits == a.splits);
    }
  }
  // Each verdict occurs: both confirmed, β1 not, β0 refuted.
  CHECK(b1.confirm_with_beta0(box, t1 * 1.02, t0 * 1.02, 30, 1 << 16)[0].confirmed);
  CHECK_FALSE(b1.confirm_with_beta0(box, t1 * (1 - 1e-6), t0 * 1.02, 30, 1 << 16)[0].confirmed);
  CHECK(b1.confirm_with_beta0(box, t1 * 1.02, t0 * 0.5, 30, 1 << 16)[1].refuted);
  const auto wrong = b0.confirm_with_beta0(box, t1 * 1.02, t0 * 1.02, 30, 1 << 16);
  CHECK_FALSE((wrong[0].confirmed || wrong[1].confirmed));
}

// The interval arithmetic (checker/iv.hpp): inside an IvRounding scope an operation's
// result encloses the exact one (1/3 is not a double: a correctly rounded interval has two
// distinct ends around it), and an Arb ball converts outward.
TEST_CASE("norm claims: CGAL intervals round outward inside their scope", "[checker]") {
  checker::Ball third = checker::Ball(1.0) / checker::Ball(3.0);
  checker::Iv q(0.0);
  {
    const checker::IvRounding scope;
    q = checker::Iv(1.0) / checker::Iv(3.0);
  }
  CHECK(q.inf() < q.sup());
  CHECK(q.inf() <= checker::lower_of(third, 1));
  CHECK(checker::upper_of(third, 1) <= q.sup());
  const checker::Iv t = checker::to_iv(third);
  CHECK(t.inf() <= checker::lower_of(third, 1));
  CHECK(checker::upper_of(third, 1) <= t.sup());
  CHECK(t.inf() < t.sup());
  const checker::Iv nan(std::nan(""), 1.0);
  CHECK(checker::up(nan) == std::numeric_limits<double>::infinity());
  CHECK(checker::lo(nan) == -std::numeric_limits<double>::infinity());
}

// Every kind's engine enclosure (NormClaim::enclose: CGAL intervals for every kind but kFg)
// contains the Arb reference (at_unit_point, 64-bit balls) at random points of random
// sub-boxes of the setup box, from the whole box down to single points (containment, not
// closeness: the reference's 64-bit ball, rounded outward, must lie inside; at a random
// point the exact value is not at an end of a correct enclosure, so it does). Sub-boxes of
// the box only: sign·N ≥ L holds there.
TEST_CASE("norm claims: the interval engine encloses the Arb reference", "[checker]") {
  const Setup s = setup();
  using NK = checker::NormKind;
  std::mt19937_64 rng(20261224);
  auto unit = [&] { return std::uniform_real_distribution<double>(0.0, 1.0)(rng); };
  int points = 0;
  for (NK kind : {NK::kInvHg, NK::kFg, NK::kX4, NK::kDfDeta, NK::kF12, NK::kSigma1, NK::kQ0,
                  NK::kBeta1, NK::kBeta0, NK::kRho22}) {
    INFO("kind " << static_cast<int>(kind));
    const checker::NormClaim claim(kind, s.cp, s.sign, s.L, s.cc);
    for (int n = 0; n < 40; ++n) {
      checker::UnitBox b = s.box;
      // 2^0 .. 2^-19 of the box for n < 20, a random point of it (width 0) for n ≥ 20.
      for (std::size_t d = 0; d < 3; ++d) {
        const double span = s.box.hi[d] - s.box.lo[d];
        const double w = n < 20 ? span * std::ldexp(1.0, -n) : 0.0;
        b.lo[d] = s.box.lo[d] + unit() * (span - w);
        b.hi[d] = b.lo[d] + w;
      }
      const std::array<double, 2> enc = claim.enclose(b);
      REQUIRE(enc[0] <= enc[1]);
      for (int m = 0; m < 4; ++m) {
        std::array<double, 3> u;
        for (std::size_t d = 0; d < 3; ++d) u[d] = b.lo[d] + unit() * (b.hi[d] - b.lo[d]);
        const std::array<double, 2> ref = claim.at_unit_point(u);
        INFO("box " << n << " point " << u[0] << " " << u[1] << " " << u[2]);
        char buf[200];
        std::snprintf(buf, sizeof buf, "enc %.17g %.17g ref %.17g %.17g", enc[0], enc[1], ref[0],
                      ref[1]);
        INFO(buf);
        CHECK(enc[0] <= ref[0]);
        CHECK(ref[1] <= enc[1]);
        ++points;
      }
    }
  }
  CHECK(points == 1600);
  // At α = 0 sin and cos are exact (0, 1) and η̄ at a dyadic u3 is exact, so the engine's
  // interval is its rounding alone: rounded to nearest instead of outward it would be a
  // point, inside which the reference's outward ball does not fit. The engine's rounding
  // scope is left behind it: round-to-nearest again (Arb and the rest of the program need it).
  for (NK kind : {NK::kInvHg, NK::kX4, NK::kDfDeta, NK::kF12, NK::kSigma1, NK::kQ0, NK::kBeta1,
                  NK::kBeta0, NK::kRho22}) {
    INFO("kind " << static_cast<int>(kind));
    const checker::NormClaim claim(kind, s.cp, s.sign, s.L, s.cc);
    for (int l = 1; l < 8; ++l) {
      checker::UnitBox b;
      b.lo = b.hi = {0.0, 0.0, l / 8.0};
      const std::array<double, 2> enc = claim.enclose(b);
      CHECK(CGAL::FPU_get_cw() == CGAL_FE_TONEAREST);
      const std::array<double, 2> ref = claim.at_unit_point(b.lo);
      INFO("u3 " << l << "/8");
      CHECK(enc[0] <= ref[0]);
      CHECK(ref[1] <= enc[1]);
    }
    CHECK(claim.confirm(s.box, 1e9, 30, 1 << 16).confirmed);
    CHECK(CGAL::FPU_get_cw() == CGAL_FE_TONEAREST);
  }
}

// A lowered bound is rejected by the interval engine for every kind, alone and paired: just
// under the largest sampled value it is not confirmed, and under half the centre's value it
// is refuted at the first evaluation; a bound a little above is confirmed.
TEST_CASE("norm claims: a lowered bound is rejected on intervals", "[checker]") {
  const Setup s = setup();
  const checker::UnitBox& box = s.box;
  using NK = checker::NormKind;
  const std::array<double, 3> mid{0.5 * (box.lo[0] + box.hi[0]), 0.5 * (box.lo[1] + box.hi[1]),
                                  0.5 * (box.lo[2] + box.hi[2])};
  for (NK kind : {NK::kX4, NK::kDfDeta, NK::kF12, NK::kQ0, NK::kBeta0, NK::kRho22}) {
    INFO("kind " << static_cast<int>(kind));
    const checker::NormClaim claim(kind, s.cp, s.sign, s.L, s.cc);
    const double top = grid_top(claim, box);
    REQUIRE(top > 0);
    CHECK_FALSE(claim.confirm(box, top * (1 - 1e-6), 30, 1 << 16).confirmed);
    const checker::Confirmation r =
        claim.confirm(box, 0.5 * claim.at_unit_point(mid)[0], 30, 1 << 16);
    CHECK(r.refuted);
    CHECK(r.evaluations == 1);
    CHECK(claim.confirm(box, top * 1.02, 30, 1 << 16).confirmed);
  }
  const checker::NormClaim b1(NK::kBeta1, s.cp, s.sign, s.L, s.cc);
  const double t1 = grid_top(b1, box);
  const double c0 = checker::NormClaim(NK::kBeta0, s.cp, s.sign, s.L, s.cc).at_unit_point(mid)[0];
  const auto pair = b1.confirm_with_beta0(box, t1 * (1 - 1e-6), 0.5 * c0, 30, 1 << 16);
  CHECK_FALSE(pair[0].confirmed);
  CHECK(pair[1].refuted);
}

// κ of (24) (checker::Kappa) on intervals likewise: its face enclosure contains the Arb
// reference at random points of random sub-boxes and at exact-input points, for the paper's
// diagonal W_g and a full one (its cross terms), the rounding mode is restored after it, and
// a lowered bound is rejected while one a little above the sampled top is confirmed.
TEST_CASE("kappa claims: the interval engine encloses the Arb reference", "[checker]") {
  const Setup s = setup();
  const checker::UnitBox& box = s.box;
  std::mt19937_64 rng(20261225);
  auto unit = [&] { return std::uniform_real_distribution<double>(0.0, 1.0)(rng); };
  for (const checker::SymMat3& W :
       {checker::SymMat3{1, 0, 0, 0.01, 0, 0.01}, checker::SymMat3{1, 0.1, 0.02, 0.5, 0.05, 0.3}}) {
    const checker::Kappa kap(s.cp, W, s.sign, s.L);
    REQUIRE(kap.end_reduction_valid());
    double top = 0;
    for (int e = 0; e < 2; ++e) {
      INFO("end " << e);
      for (int n = 0; n < 40; ++n) {
        checker::UnitBox b = box;
        for (std::size_t d = 0; d < 2; ++d) {
          const double span = box.hi[d] - box.lo[d];
          const double w = n < 20 ? span * std::ldexp(1.0, -n) : 0.0;
          b.lo[d] = box.lo[d] + unit() * (span - w);
          b.hi[d] = b.lo[d] + w;
        }
        const std::array<double, 2> enc = kap.enclose(b, e);
        for (int m = 0; m < 4; ++m) {
          const double u1 = b.lo[0] + unit() * (b.hi[0] - b.lo[0]),
                       u2 = b.lo[1] + unit() * (b.hi[1] - b.lo[1]);
          const std::array<double, 2> ref = kap.at_unit_point(u1, u2, e);
          INFO("box " << n << " point " << u1 << " " << u2);
          CHECK(enc[0] <= ref[0]);
          CHECK(ref[1] <= enc[1]);
          top = std::max(top, ref[0]);
        }
      }
      checker::UnitBox z;
      z.lo = z.hi = {0.0, 0.0, 0.0};  // α = 0: sin, cos exact
      const std::array<double, 2> enc = kap.enclose(z, e);
      CHECK(CGAL::FPU_get_cw() == CGAL_FE_TONEAREST);
      const std::array<double, 2> ref = kap.at_unit_point(0.0, 0.0, e);
      CHECK(enc[0] <= ref[0]);
      CHECK(ref[1] <= enc[1]);
    }
    REQUIRE(top > 0);
    CHECK_FALSE(kap.confirm(box, top * (1 - 1e-6), 30, 1 << 16).confirmed);
    const double c =
        kap.at_unit_point(0.5 * (box.lo[0] + box.hi[0]), 0.5 * (box.lo[1] + box.hi[1]), 0)[0];
    const checker::Confirmation r = kap.confirm(box, 0.5 * c, 30, 1 << 16);
    CHECK(r.refuted);
    CHECK(r.evaluations == 1);
    CHECK(kap.confirm(box, top * 1.02, 30, 1 << 16).confirmed);
    CHECK(CGAL::FPU_get_cw() == CGAL_FE_TONEAREST);
  }
}
