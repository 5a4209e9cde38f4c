// The checker's second transcription of det H̄_g against a plain-double 3×3 determinant of
// (18) built from finite differences of f = Ψ(f_c(α), η̄) (35)–(37); containment and
// convergence of its box enclosures.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <random>

#include "skateproof/checker/det_hg.hpp"

namespace {

using skateproof::checker::CaseParams;
using skateproof::checker::DetHg;
using skateproof::checker::UnitBox;

// (35)–(37) in doubles, written from the paper independently of det_hg.cpp: f1..f4.
std::array<double, 4> f_paper(const CaseParams& p, double a1, double a2, double eta) {
  const double e1 = p.eps_sign * p.eps1, e3 = p.eps_sign * p.eps3, e2 = p.eps2, e4 = p.eps4;
  const double fc1 = e1 * (std::sin(a1) + p.mu) + e3 * (std::sin(a2) + p.mu);
  const double fc2 = e2 * std::cos(a1);
  const double fc3 = e1 * e2 / 4 * std::sin(2 * a1) - e4 * std::cos(a2);
  const double fc4 = e1 * e1 * e2 / 6 * std::sin(a1) * std::sin(a1) * std::cos(a1) -
                     e3 * e4 / 4 * std::sin(2 * a2) - e1 * e4 * std::sin(a1) * std::cos(a2);
  const double w = fc3 + eta * fc1;
  return {fc1, fc4 + eta * fc1 * fc1 / 2, std::atan(w),
          (fc2 + eta) / std::pow(1 + w * w, 1.5) - eta};
}

// det of H̄_g = [[cos f3, −∂f1/∂α], [sin f3, −∂f2/∂α], [x4* = f4 + η̄, −∂f3/∂α]], central
// differences with step h: truncation O(h²) ≈ 1e-10, rounding ≈ 1e-16/h ≈ 1e-11.
double det_fd(const CaseParams& p, double a1, double a2, double eta) {
  const double h = 1e-5;
  const auto f = f_paper(p, a1, a2, eta);
  const auto p1 = f_paper(p, a1 + h, a2, eta), m1 = f_paper(p, a1 - h, a2, eta);
  const auto p2 = f_paper(p, a1, a2 + h, eta), m2 = f_paper(p, a1, a2 - h, eta);
  double H[3][3];
  const double col0[3] = {std::cos(f[2]), std::sin(f[2]), f[3] + eta};
  for (int i = 0; i < 3; ++i) {
    H[i][0] = col0[i];
    H[i][1] = -(p1[i] - m1[i]) / (2 * h);
    H[i][2] = -(p2[i] - m2[i]) / (2 * h);
  }
  return H[0][0] * (H[1][1] * H[2][2] - H[1][2] * H[2][1]) -
         H[0][1] * (H[1][0] * H[2][2] - H[1][2] * H[2][0]) +
         H[0][2] * (H[1][0] * H[2][1] - H[1][1] * H[2][0]);
}

CaseParams paper(int mu, int sign) { return {0.15, 2.0, 0.8, 0.64, mu, sign, -1.0, 1.0}; }

}  // namespace

TEST_CASE("det_hg: transcription equals the 3x3 determinant of (18)", "[checker]") {
  std::mt19937_64 rng(20260412);
  std::uniform_real_distribution<double> ang(-7.0, 7.0), eta(-1.5, 1.5);
  // Other parameter sets too, so a slip cancelled by the paper's values cannot hide.
  const CaseParams sets[] = {paper(0, 1),
                             paper(1, 1),
                             paper(0, -1),
                             paper(1, -1),
                             {0.3, -1.1, 0.9, 0.5, 1, 1, -1, 1},
                             {-0.2, 0.7, 1.3, -2.0, 0, -1, -1, 1}};
  for (const auto& p : sets) {
    const DetHg det(p);
    for (int n = 0; n < 300; ++n) {
      const double a1 = ang(rng), a2 = ang(rng), e = eta(rng);
      const auto v = det.at_point(a1, a2, e);
      REQUIRE(v[0] <= v[1]);
      REQUIRE(v[1] - v[0] < 1e-15);
      // Tolerance: the finite-difference error (≈1e-10) times the other entries (≤ 10).
      REQUIRE(std::fabs(0.5 * (v[0] + v[1]) - det_fd(p, a1, a2, e)) < 1e-8);
    }
  }
}

TEST_CASE("det_hg: box bounds hold at sampled points and converge", "[checker]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int mu = 0; mu <= 1; ++mu)
    for (int sign : {1, -1}) {
      const DetHg det(paper(mu, sign));
      for (int n = 0; n < 60; ++n) {
        const int la = 3 + n % 5, le = 1 + n % 4;
        const double wa = std::ldexp(1.0, -la), we = std::ldexp(1.0, -le);
        UnitBox b;
        b.lo = {std::floor(unit(rng) / wa) * wa, std::floor(unit(rng) / wa) * wa,
                std::floor(unit(rng) / we) * we};
        b.hi = {b.lo[0] + wa, b.lo[1] + wa, b.lo[2] + we};
        const double lo = det.lower_bound(b, 1, std::numeric_limits<double>::infinity()).lower;
        const double neg = det.lower_bound(b, -1, std::numeric_limits<double>::infinity()).lower;
        for (int s = 0; s < 30; ++s) {
          std::array<double, 3> u;
          for (int d = 0; d < 3; ++d) u[d] = b.lo[d] + unit(rng) * (b.hi[d] - b.lo[d]);
          const auto v = det.at_unit_point(u);
          REQUIRE(lo <= v[1]);    // det ≥ lo on the box
          REQUIRE(neg <= -v[0]);  // −det ≥ neg on the box
        }
      }
      // Convergence: on boxes shrinking around a point the bound approaches the value
      // there, at least linearly (the Taylor form is second order near a minimum).
      const std::array<double, 3> u0 = {0.3, 0.55, 0.7};
      double prev_gap = std::numeric_limits<double>::infinity();
      for (int l = 6; l <= 14; l += 2) {
        const double w = std::ldexp(1.0, -l);
        UnitBox b;
        for (int d = 0; d < 3; ++d) {
          b.lo[d] = std::floor(u0[d] / w) * w;
          b.hi[d] = b.lo[d] + w;
        }
        const double lo = det.lower_bound(b, 1, std::numeric_limits<double>::infinity()).lower;
        const double gap = det.at_unit_point(b.lo)[1] - lo;
        INFO("level " << l << ": gap " << gap << ", previous " << prev_gap);
        REQUIRE(gap >= 0);
        // Box 4× smaller: gap at least 3.5× smaller, until it reaches rounding (~1e-15).
        REQUIRE((gap < prev_gap / 3.5 || gap < 1e-14));
        prev_gap = gap;
      }
    }
}

TEST_CASE("det_hg: sampled minima agree with the sampled reference values", "[checker]") {
  // Sampled min det H̄_g ≈ 0.011816 (μ = 0), 0.003291 (μ = 1), same for both signs;
  // a 97×97×17 grid lands within 0.5 % of those (the grid's spacing allows that much).
  const double want[2] = {0.011816, 0.003291};
  for (int mu = 0; mu <= 1; ++mu)
    for (int sign : {1, -1}) {
      const DetHg det(paper(mu, sign));
      double m = std::numeric_limits<double>::infinity();
      for (int i = 0; i <= 96; ++i)
        for (int j = 0; j <= 96; ++j)
          for (int k = 0; k <= 16; ++k)
            m = std::min(m, det.at_unit_point({i / 96.0, j / 96.0, k / 16.0})[1]);
      CHECK(m > 0);
      CHECK(std::fabs(m - want[mu]) < 0.005 * want[mu]);
    }
}
