// The certified transversality map: src/skateproof/certify/paving.hpp.
// What a cell's status claims is checked against sampled points with the full 3×3 determinant
// det_H_g_bar (not the closed form the map proves on), against the 3-D certifier, and against
// the region derived by hand below.
#include "skateproof/certify/paving.hpp"

#include <tbb/global_control.h>

#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>
#include <cmath>
#include <numbers>
#include <random>

#include "skateproof/certify/certify.hpp"
#include "skateproof/cli/map_output.hpp"
#include "skateproof/cli/slice_file.hpp"
#include "skateproof/transverse/first_subsystem.hpp"
#include "support/slice_text.hpp"

using namespace skateproof;

namespace {

const std::string kSlices = std::string(SKATEPROOF_SOURCE_DIR) + "/data/slices/";
const std::string kMaps = std::string(SKATEPROOF_SOURCE_DIR) + "/data/maps/";

using test::kSlice;

double N(const std::array<double, 4>& e, double a1, double a2) {
  return det_H_g_bar_numerator(transverse::FcParams<double>{e[0], e[1], e[2], e[3], 0.0}, a1, a2);
}

// By hand: with A = ε1ε2ε3ε4/4, N/A = 1 + (4/(3x)) s1 s2 − (1/(3z)) c1 s1 c2, x = ε3/ε1,
// z = ε4/(ε1ε2). The max over α2 of the α-dependent part is |s1|·sqrt(16/(9x²) + c1²/(9z²));
// maximising over s1² gives: N has one sign on T² iff |x| > 4/3 and
// |z| > (3/16)(x² − |x| sqrt(x² − 16/9)). (Checked numerically on a 120² α grid at 3000
// random (x, z) while writing this.) The slice's y is ε4/ε2, so z = y/ε1.
bool transverse_by_hand(double x, double y, double eps1) {
  const double z = std::fabs(y / eps1);
  x = std::fabs(x);
  return x > 4.0 / 3.0 && z > 3.0 / 16.0 * (x * x - x * std::sqrt(x * x - 16.0 / 9.0));
}

std::array<double, 2> lerp(const certify::MapCell& c, double u, double v) {
  return {c.x_lo + (c.x_hi - c.x_lo) * u, c.y_lo + (c.y_hi - c.y_lo) * v};
}

}  // namespace

TEST_CASE("map: every status is a property of every point of its cell", "[io][map]") {
  const certify::Slice s = cli::parse_slice(kSlice, "s.toml");
  const certify::MapResult m = certify::build_map(s);
  std::size_t n[3] = {0, 0, 0};
  for (const auto& c : m.leaves) ++n[int(c.status)];
  // The slice holds both regions and the boundary (x = 4/3 and the curve y ≈ 0.026..0.05).
  REQUIRE(n[0] > 0);
  REQUIRE(n[1] > 0);
  REQUIRE(n[2] > 0);

  // Sample points of a cell: corners, edges' midpoints, centre, and seeded random ones.
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  auto samples = [&](const certify::MapCell& c) {
    std::vector<std::array<double, 2>> p;
    for (double u : {0.0, 0.5, 1.0})
      for (double v : {0.0, 0.5, 1.0}) p.push_back(lerp(c, u, v));
    for (int k = 0; k < 4; ++k) p.push_back(lerp(c, u01(rng), u01(rng)));
    return p;
  };
  constexpr int kA = 48;  // α grid: N has degree 2 in each α_i; plus random α below
  for (const auto& c : m.leaves) {
    for (const auto& q : samples(c)) {
      const auto e = certify::slice_eps(s, q[0], q[1]);
      double nmin = INFINITY, nmax = -INFINITY;
      for (int i = 0; i < kA; ++i)
        for (int j = 0; j < kA; ++j) {
          const double v =
              N(e, 2 * std::numbers::pi * i / kA + 0.01, 2 * std::numbers::pi * j / kA + 0.02);
          nmin = std::min(nmin, v), nmax = std::max(nmax, v);
        }
      if (c.status == certify::CellStatus::kTransverse) {
        INFO("transverse cell x [" << c.x_lo << ", " << c.x_hi << "] y [" << c.y_lo << ", "
                                   << c.y_hi << "] at (" << q[0] << ", " << q[1] << ")");
        CHECK(transverse_by_hand(q[0], q[1], s.eps[0]));
        // One sign, and |N| ≥ the proven margin (double rounding: relative 1e-12).
        CHECK(c.sign * nmin > 0);
        CHECK(c.sign * nmax > 0);
        CHECK(std::min(std::fabs(nmin), std::fabs(nmax)) >= c.margin * (1 - 1e-12));
        // The full determinant (19), not the closed form: |det| ≥ det_lower for every μ, sign.
        for (int t = 0; t < 6; ++t) {
          const double a1 = 2 * std::numbers::pi * u01(rng), a2 = 2 * std::numbers::pi * u01(rng);
          const double eta = s.domain.eta_lo + (s.domain.eta_hi - s.domain.eta_lo) * u01(rng);
          for (int mu : s.mu)
            for (double sg : {1.0, -1.0}) {
              const transverse::FcParams<double> p{sg * e[0], e[1], sg * e[2], e[3], double(mu)};
              const double d = det_H_g_bar(p, a1, a2, eta);
              CHECK(c.sign * d > 0);
              CHECK(std::fabs(d) >= c.det_lower * (1 - 1e-9));
            }
        }
      } else if (c.status == certify::CellStatus::kNotTransverse) {
        INFO("not transverse cell x [" << c.x_lo << ", " << c.x_hi << "] y [" << c.y_lo << ", "
                                       << c.y_hi << "] at (" << q[0] << ", " << q[1] << ")");
        CHECK_FALSE(transverse_by_hand(q[0], q[1], s.eps[0]));
        // A sign change on the α grid, independent of the cell's witnesses...
        CHECK(nmin < 0);
        CHECK(nmax > 0);
        // ... and at the witnesses, in the full determinant (η̄ = 0, μ = 0).
        const transverse::FcParams<double> p{e[0], e[1], e[2], e[3], 0.0};
        CHECK(det_H_g_bar(p, c.alpha_pos[0], c.alpha_pos[1], 0.0) > 0);
        CHECK(det_H_g_bar(p, c.alpha_neg[0], c.alpha_neg[1], 0.0) < 0);
      }
    }
  }
}

TEST_CASE("map: agrees with the 3-D certifier at cell centres", "[io][map]") {
  const certify::Slice s = cli::parse_slice(kSlice, "s.toml");
  const certify::MapResult m = certify::build_map(s);
  certify::CertifyOptions co;
  co.max_boxes = 50000;
  co.max_seconds = 1e9;
  int checked[2] = {0, 0};
  for (const auto& c : m.leaves) {
    if (c.status == certify::CellStatus::kUndecided) continue;
    const int k = c.status == certify::CellStatus::kTransverse ? 0 : 1;
    if (checked[k] >= 6) continue;
    ++checked[k];
    const auto e = certify::slice_eps(s, 0.5 * (c.x_lo + c.x_hi), 0.5 * (c.y_lo + c.y_hi));
    model::Params p;
    p.transverse = model::TransverseConfig{e[0], e[1], e[2], e[3], 0.6, 0.6, s.mu, s.sign_switch};
    p.domain = s.domain;
    const auto r = certify::certify(p, co);
    INFO("cell x [" << c.x_lo << ", " << c.x_hi << "] y [" << c.y_lo << ", " << c.y_hi << "]");
    CHECK(r.verdict == (k == 0 ? certify::Verdict::kCertified : certify::Verdict::kViolated));
    if (k == 0)
      // U is |det H̄_g| proven at a point of the centre's domain, so at least the cell's
      // proven lower bound: two independent proofs must agree on this.
      for (const auto& cs : r.cases) CHECK(cs.min_abs_upper >= c.det_lower);
  }
  CHECK(checked[0] == 6);
  CHECK(checked[1] == 6);
}

TEST_CASE("map: the paper's set lies in a transverse cell of the shipped map", "[io][map]") {
  // Reads the committed data/maps CSV (what a user opens), not a recomputation: checks/
  // proves separately that regenerating the small map gives the committed cells.
  std::ifstream in(kMaps + "paper-neighbourhood.csv");
  REQUIRE(in);
  // (ε3/ε1, ε4/ε2) of (0.15, 2, 0.8, 0.64): x enclosed rigorously, y = 0.64/2 exactly.
  const Interval x = Interval(0.8) / Interval(0.15);
  const double y = 0.64 / 2.0;
  std::string line;
  int found = 0, rows = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("x_lo,", 0) == 0) continue;
    ++rows;
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string cell; std::getline(ls, cell, ',');) f.push_back(cell);
    REQUIRE(f.size() >= 8);
    const double x_lo = std::stod(f[0]), x_hi = std::stod(f[1]);
    const double y_lo = std::stod(f[2]), y_hi = std::stod(f[3]);
    if (x_lo < x.lower() && x.upper() < x_hi && y_lo < y && y < y_hi) {
      ++found;
      CHECK(f[4] == "transverse");
      CHECK(std::stod(f[7]) > 0);  // margin_N
    }
  }
  CHECK(rows > 100);
  CHECK(found == 1);
  const certify::Slice s = cli::load_slice(kSlices + "paper-neighbourhood.toml");
  const auto e = certify::slice_eps(s, x.lower(), y);
  CHECK(e[3] == 0.64);
}

TEST_CASE("map: the same paving for any thread count", "[io][map]") {
  const certify::Slice s = cli::parse_slice(kSlice, "s.toml");
  std::string one, two;
  {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 1);
    one = cli::map_csv(certify::build_map(s), {});
  }
  {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 2);
    two = cli::map_csv(certify::build_map(s), {});
  }
  CHECK(one == two);
}

TEST_CASE("map: cells pave the slice without overlap", "[io][map]") {
  const certify::Slice s = cli::parse_slice(kSlice, "s.toml");
  const certify::MapResult m = certify::build_map(s);
  // Areas in units of the finest cells add up to the whole slice.
  std::uint64_t area = 0;
  for (const auto& c : m.leaves) area += std::uint64_t(1) << (2 * (s.max_depth - c.depth));
  CHECK(area == std::uint64_t(1) << (2 * s.max_depth));
  for (const auto& c : m.leaves) {
    const auto b = certify::cell_bounds(s, c.depth, c.ix, c.iy);
    CHECK(b[0] <= c.x_lo);  // the proven hull contains the listed cell
    CHECK(c.x_hi <= b[1]);
    CHECK(b[2] <= c.y_lo);
    CHECK(c.y_hi <= b[3]);
  }
}

TEST_CASE("map: the boundary of (38) in the ratio slice", "[io][map]") {
  // With x = ε3/ε1, y = ε4/ε2, (38) reads |x| > 4/3 and |y| > |ε1| / (2(3 − 4/|x|)).
  const certify::Slice s = cli::parse_slice(kSlice, "s.toml");
  const auto seg = certify::condition_38_boundary(s, 64);
  REQUIRE_FALSE(seg.empty());
  for (const auto& q : seg)
    for (int k = 0; k < 2; ++k) {
      const double x = q[2 * k], y = q[2 * k + 1];
      const double curve = x > 4.0 / 3.0 ? 0.15 / (2 * (3 - 4 / x)) : INFINITY;
      INFO("(" << x << ", " << y << ")");
      // Crossings are bisected to 2^-40 of a grid edge.
      CHECK((std::fabs(x - 4.0 / 3.0) < 1e-9 || std::fabs(y - curve) < 1e-9 * (1 + curve)));
    }
}
