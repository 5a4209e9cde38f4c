// The Sec. V chart as shipped, its breakpoints and velocity jumps, and file validation.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <string>

#include "skateproof/model/params.hpp"
#include "skateproof/reference/reference.hpp"

namespace {

using namespace skateproof;
const std::string kChart = SKATEPROOF_SOURCE_DIR "/data/references/paper-section5.toml";

// Values of the chart are sums of a few double terms: exact up to a few ulps.
constexpr double kChartTol = 1e-12;

std::string write_tmp(const std::string& name, const std::string& text) {
  const std::string path = std::string("/tmp/skateproof_reference_test_") + name + ".toml";
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& text) {
  try {
    load_reference(write_tmp("bad", text));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("Sec. V chart: pieces, breakpoints and values", "[reference]") {
  const Reference r = load_reference(kChart);
  REQUIRE(r.pieces.size() == 12);
  REQUIRE(r.breakpoints() == std::vector<double>{5, 9, 13, 16, 26, 29, 32, 37, 42, 47, 60});
  REQUIRE(r.t_end() == 70.0);
  // Spot values from the chart of Sec. V.
  REQUIRE((r.u_r(7.0) - Vec3<double>(1.2, 0, 0.4)).norm() < kChartTol);
  REQUIRE((r.u_r(10.0) - Vec3<double>(1.2, 0, 0.6)).norm() < kChartTol);
  const double w = 2.0 / 1.75 * std::numbers::pi;
  REQUIRE((r.u_r(14.0) - Vec3<double>(1.2, 0, 0.3 * w * std::cos(w))).norm() < kChartTol);
  REQUIRE((r.u_r(27.0) - Vec3<double>(0.6, 0, -0.08)).norm() < kChartTol);
  REQUIRE((r.u_r(30.0) - Vec3<double>(1.8, 0, -0.32)).norm() < kChartTol);
  REQUIRE((r.u_r(34.0) - Vec3<double>(0, -0.2, 0)).norm() < kChartTol);
  REQUIRE((r.u_r(44.0) - Vec3<double>(0, -0.3, 0)).norm() < kChartTol);
  REQUIRE((r.u_r(50.0) - Vec3<double>(-0.6, 0, -0.18)).norm() < kChartTol);
  REQUIRE(r.u_r(65.0).norm() == 0.0);
  // Right-continuity at a breakpoint.
  REQUIRE(r.u_r(5.0)(0) == 1.2);
  REQUIRE(r.u_r(4.999999)(0) == 0.0);
  // Derivative of the cosine piece.
  REQUIRE(std::fabs(r.u_r_dot_piece(3, 14.0)(2) + 0.3 * w * w * std::sin(w)) < kChartTol);
}

TEST_CASE("Sec. V chart: which breakpoints are velocity jumps", "[reference]") {
  // Sec. V lists t = 5, 16, 32, 60. Those are exactly the jumps of the linear velocity
  // (u_r1, u_r2); the angular velocity u_r3 also jumps at t = 13 (0 → 0.3·(8/7)π) and t = 26
  // (0.3 → 0), which the paper's list omits. t = 16 and 32 jump in u_r3 too.
  const Reference r = load_reference(kChart);
  std::vector<double> all, linear;
  for (const VelocityJump& j : r.velocity_jumps(kChartTol)) {
    all.push_back(j.t);
    if ((j.left.head<2>() - j.right.head<2>()).norm() > kChartTol) linear.push_back(j.t);
  }
  REQUIRE(all == std::vector<double>{5, 13, 16, 26, 32, 60});
  REQUIRE(linear == std::vector<double>{5, 16, 32, 60});
  const double w = 2.0 / 1.75 * std::numbers::pi;
  for (const VelocityJump& j : r.velocity_jumps(kChartTol)) {
    if (j.t == 13) REQUIRE(std::fabs(j.right(2) - 0.3 * w) < kChartTol);
    if (j.t == 26) REQUIRE(std::fabs(j.left(2) - 0.3) < kChartTol);
  }
}

TEST_CASE("Sec. V chart: |u_r1| = 0.1 switching instants", "[reference]") {
  // Inside pieces, |u_r1| crosses 0.1 at 26 + 1/6 (0.6(t − 26)) and 47.5 (−0.2(t − 47)); the
  // other switches happen at breakpoints (5, 16, 32, 60).
  const Reference r = load_reference(kChart);
  const auto c = r.threshold_crossings(0.1);
  REQUIRE(c.size() == 2);
  REQUIRE(std::fabs(c[0] - (26.0 + 1.0 / 6.0)) < 1e-12);
  REQUIRE(std::fabs(c[1] - 47.5) < 1e-12);
}

TEST_CASE("reference files: one-line errors", "[reference]") {
  const std::string ok = "[[piece]]\nt0 = 0.0\nt1 = 1.0\nu1 = []\nu2 = []\nu3 = []\n";
  REQUIRE(error_of(ok).empty());
  REQUIRE(error_of("extra = 1\n" + ok).find(": extra: unknown key") != std::string::npos);
  REQUIRE(error_of("[[piece]]\nt0 = 0.0\nt1 = 1.0\nu1 = []\nu2 = []\n")
              .find(": piece[0].u3: missing key") != std::string::npos);
  REQUIRE(error_of("[[piece]]\nt0 = 0.0\nt1 = nan\nu1 = []\nu2 = []\nu3 = []\n")
              .find(": piece[0].t1: must be finite") != std::string::npos);
  REQUIRE(error_of("[[piece]]\nt0 = 0.0\nt1 = 1.0\nu1 = [{coef = \"a\"}]\nu2 = []\nu3 = []\n")
              .find(": piece[0].u1[0].coef: expected a number") != std::string::npos);
  REQUIRE(error_of("[[piece]]\nt0 = 0.0\nt1 = 1.0\nu1 = [{coef = 1, freq = 2}]\nu2 = []\nu3 = []\n")
              .find(": piece[0].u1[0].freq: only allowed with trig") != std::string::npos);
  REQUIRE(error_of("[[piece]]\nt0 = 0.0\nt1 = 1.0\nu1 = [{coef = 1, trig = \"tan\", freq = 1}]\nu2 "
                   "= []\nu3 = []\n")
              .find(": piece[0].u1[0].trig: expected") != std::string::npos);
  REQUIRE(error_of(ok + "[[piece]]\nt0 = 2.0\nt1 = 3.0\nu1 = []\nu2 = []\nu3 = []\n")
              .find(": piece[1].t0: must equal the previous") != std::string::npos);
  REQUIRE(error_of("[[piece]]\nt0 = 1.0\nt1 = 1.0\nu1 = []\nu2 = []\nu3 = []\n")
              .find(": piece[0].t1: must be greater") != std::string::npos);
  REQUIRE(error_of("[[piece]\n").find(": (file): TOML syntax error") != std::string::npos);
  // Exactly one line.
  REQUIRE(error_of("extra = 1\n" + ok).find('\n') == std::string::npos);
  REQUIRE(error_of(ok + "extra = 1\n").find(": piece[0].extra: unknown key") != std::string::npos);
}
