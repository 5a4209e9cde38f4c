// The exact transversality region (src/skateproof/certify/region.hpp, Theorem
// transverse_iff_region of proofs/theorems/Region.v) against its square-root form, against the
// shipped maps, and against the branch and bound on seeded random parameter sets: the two
// routes are independent proofs, so where both decide they must agree.
#include "skateproof/certify/region.hpp"

#include <tbb/parallel_for.h>

#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "skateproof/certify/paving.hpp"
#include "skateproof/cli/slice_file.hpp"
#include "skateproof/transverse/first_subsystem.hpp"

using namespace skateproof;
using certify::RegionVerdict;

// Both scalars of the formula: a formula that breaks for one breaks the build.
template std::array<double, 3> skateproof::certify::region_polynomials(const double&, const double&,
                                                                       const double&,
                                                                       const double&);
template std::array<Interval, 3> skateproof::certify::region_polynomials(const Interval&,
                                                                         const Interval&,
                                                                         const Interval&,
                                                                         const Interval&);

namespace {

// The region as the theorem states it (Definition region, with zmin and its square root).
bool region_sqrt_form(double e1, double e2, double e3, double e4) {
  const double x = std::fabs(e3 / e1), z = std::fabs(e4 / (e1 * e2));
  return x > 4.0 / 3.0 && z > 3.0 / 16.0 * (x * x - x * std::sqrt(x * x - 16.0 / 9.0));
}

// The slice files moved from data/maps to data/slices; accept either place.
std::string slice_file(const std::string& stem) {
  const std::string root = SKATEPROOF_SOURCE_DIR;
  for (const char* d : {"/data/slices/", "/data/maps/"})
    if (std::filesystem::exists(root + d + stem + ".toml")) return root + d + stem + ".toml";
  return root + "/data/maps/" + stem + ".toml";
}

// ε1..ε4 over a box of the slice (rigorous: products of enclosures).
std::array<Interval, 4> eps_box(const certify::Slice& s, const Interval& X, const Interval& Y) {
  std::array<Interval, 4> e;
  for (int i = 0; i < 4; ++i) e[i] = Interval(s.eps[i]);
  for (const auto& [a, v] : {std::pair{s.x, X}, std::pair{s.y, Y}})
    e[a.num - 1] = a.den ? v * Interval(s.eps[a.den - 1]) : v;
  return e;
}

// A one-point slice (plain axes ε3, ε4 with lo = hi) whose only cell is the set ε itself.
certify::Slice point_slice(double e1, double e2, double e3, double e4, std::uint64_t boxes) {
  certify::Slice s;
  s.x = {"eps3", 3, 0, e3, e3};
  s.y = {"eps4", 4, 0, e4, e4};
  s.eps = {e1, e2, 0, 0};
  s.mu = {0};
  s.domain = {-1, 1};
  s.max_boxes = boxes;
  return s;
}

}  // namespace

TEST_CASE("region: special points", "[region]") {
  // The paper's set (Sec. V): transverse (paper_set_transverse), for both signs of (ε1, ε3).
  CHECK(certify::region_verdict(0.15, 2, 0.8, 0.64) == RegionVerdict::kTransverse);
  CHECK(certify::region_verdict(-0.15, 2, -0.8, 0.64) == RegionVerdict::kTransverse);
  // cond38_not_necessary's set: x = 16/3, z = 1/5, transverse although (38) fails.
  CHECK(certify::region_verdict(0.15, 2, 0.8, 0.06) == RegionVerdict::kTransverse);
  CHECK_FALSE(model::condition_38(0.15, 2, 0.8, 0.06));
  // |x| = 4/3 exactly (ε1 = 3, ε3 = 4): on the boundary, so not transverse (strict inequality).
  CHECK(certify::region_verdict(3, 1, 4, 100) == RegionVerdict::kNotTransverse);
  // x = 5/3, z = 5/24 (ε = 3, 1, 5, 5/8, all exact): 16z² + x² = 6x²|z| and x² > 16z², a
  // boundary point of the second branch; g[2] is exactly 0 in floating point.
  CHECK(certify::region_verdict(3, 1, 5, 0.625) == RegionVerdict::kNotTransverse);
  // One ulp inside or outside: never the wrong certain answer.
  CHECK(certify::region_verdict(3, 1, 5, std::nextafter(0.625, 1.0)) !=
        RegionVerdict::kNotTransverse);
  CHECK(certify::region_verdict(3, 1, 5, std::nextafter(0.625, 0.0)) != RegionVerdict::kTransverse);
  // Outside the theorem's hypotheses (some εi = 0): undecided, whatever the polynomials say.
  CHECK(certify::region_verdict(0, 2, 0.8, 0.64) == RegionVerdict::kUndecided);
  CHECK(certify::region_verdict(0.15, 2, 0.8, 0) == RegionVerdict::kUndecided);
  // A box straddling the boundary |x| = 4/3 is undecided; boxes on either side are decided.
  const Interval e3(3.9, 4.1);
  CHECK(certify::region_verdict({Interval(3), Interval(1), e3, Interval(100)}) ==
        RegionVerdict::kUndecided);
  CHECK(certify::region_verdict({Interval(3), Interval(1), Interval(4.1, 5), Interval(100)}) ==
        RegionVerdict::kTransverse);
  CHECK(certify::region_verdict({Interval(3), Interval(1), Interval(1, 3.9), Interval(100)}) ==
        RegionVerdict::kNotTransverse);
}

TEST_CASE("region: polynomial form equals the square-root form; boxes enclose points", "[region]") {
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int decided = 0;
  for (int k = 0; k < 20000; ++k) {
    const double e1 = 2 * u(rng), e2 = 3 * u(rng), x = 4 * u(rng), z = 0.5 * u(rng);
    const double e3 = x * e1, e4 = z * e1 * e2;
    const RegionVerdict v = certify::region_verdict(e1, e2, e3, e4);
    if (v == RegionVerdict::kUndecided) continue;
    ++decided;
    INFO("eps = " << e1 << ", " << e2 << ", " << e3 << ", " << e4);
    CHECK((v == RegionVerdict::kTransverse) == region_sqrt_form(e1, e2, e3, e4));
    CHECK((v == RegionVerdict::kTransverse) == certify::in_region_double(e1, e2, e3, e4));
    // Containment: the interval polynomials enclose the double ones.
    const auto gi =
        certify::region_polynomials(Interval(e1), Interval(e2), Interval(e3), Interval(e4));
    const auto gd = certify::region_polynomials(e1, e2, e3, e4);
    for (int i = 0; i < 3; ++i) CHECK(in(gd[i], gi[i]));
    // A box around the point: a decided box decides every sampled point of it the same way.
    const double h = 1e-3;
    const std::array<Interval, 4> box{Interval(e1 - h * std::fabs(e1), e1 + h * std::fabs(e1)),
                                      Interval(e2), Interval(e3), Interval(e4)};
    const RegionVerdict vb = certify::region_verdict(box);
    if (vb != RegionVerdict::kUndecided)
      for (double t : {-1.0, -0.5, 0.0, 0.5, 1.0})
        CHECK((vb == RegionVerdict::kTransverse) ==
              certify::in_region_double(e1 + t * h * std::fabs(e1), e2, e3, e4));
  }
  CHECK(decided > 19000);
}

TEST_CASE("region: agrees with every decided cell of the shipped maps", "[region]") {
  for (const std::string stem : {"small", "paper-neighbourhood"}) {
    const certify::Slice s = cli::load_slice(slice_file(stem));
    std::ifstream in(std::string(SKATEPROOF_SOURCE_DIR) + "/data/maps/" + stem + ".csv");
    REQUIRE(in);
    std::string line;
    int cells = 0, both = 0;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#' || line.rfind("x_lo", 0) == 0) continue;
      std::stringstream ls(line);
      std::string f[6];
      for (auto& x : f) std::getline(ls, x, ',');
      const double x_lo = std::stod(f[0]), y_lo = std::stod(f[2]);
      const int depth = std::stoi(f[5]);
      // The cell's index from its lower corner (corners are lo + (hi − lo)·i/2^depth).
      const auto index = [&](const certify::SliceAxis& a, double c) {
        return std::uint32_t(std::lround((c - a.lo) / (a.hi - a.lo) * std::ldexp(1.0, depth)));
      };
      const std::uint32_t ix = index(s.x, x_lo), iy = index(s.y, y_lo);
      const auto b = certify::cell_bounds(s, depth, ix, iy);
      REQUIRE(b[0] <= x_lo);
      REQUIRE(y_lo >= b[2]);
      const RegionVerdict v =
          certify::region_verdict(eps_box(s, Interval(b[0], b[1]), Interval(b[2], b[3])));
      ++cells;
      if (v == RegionVerdict::kUndecided || f[4] == "undecided") continue;
      ++both;
      INFO(stem << ": " << line);
      CHECK(f[4] == (v == RegionVerdict::kTransverse ? "transverse" : "not_transverse"));
    }
    // Cells on y = 0 (ε4 = 0 on their edge) are outside the theorem's hypotheses.
    INFO(stem << ": " << cells << " cells, " << both << " decided by both routes");
    CHECK(cells > 100);
    CHECK(both > cells / 3);
  }
}

// ~1e5 seeded random sets, each decided by the theorem and by the map's branch and bound
// (witness search, then the α branch and bound of ±N with a 300-box budget).
TEST_CASE("region: agrees with the branch and bound on 100000 random sets", "[region][slow]") {
  constexpr int kSets = 100000;
  constexpr int kChunk = 1000;
  std::atomic<int> disagree{0}, both{0}, theorem_only{0}, bnb_only{0}, neither{0};
  std::vector<std::string> first_bad(kSets / kChunk);
  tbb::parallel_for(0, kSets / kChunk, [&](int chunk) {
    std::mt19937_64 rng(1600 + chunk);  // one seed per chunk: independent of the thread count
    std::uniform_real_distribution<double> u(0.0, 1.0);
    auto sgn = [&] { return u(rng) < 0.5 ? -1.0 : 1.0; };
    for (int k = 0; k < kChunk; ++k) {
      const double e1 = sgn() * (0.05 + 1.95 * u(rng)), e2 = sgn() * (0.1 + 2.9 * u(rng));
      // Half the sets near the boundary z = zmin(x) (|x| > 4/3), half anywhere.
      double x, z;
      if (k % 2 == 0) {
        x = 4.0 / 3.0 + 4.0 * u(rng) * u(rng);
        const double zmin = 3.0 / 16.0 * (x * x - x * std::sqrt(x * x - 16.0 / 9.0));
        z = zmin * (1.0 + 0.2 * (u(rng) - 0.5));
      } else {
        x = 6.0 * u(rng);
        z = 0.6 * u(rng);
      }
      const double e3 = sgn() * x * e1, e4 = sgn() * z * e1 * e2;
      const RegionVerdict v = certify::region_verdict(e1, e2, e3, e4);
      const certify::MapCell c =
          certify::classify_cell_bnb(point_slice(e1, e2, e3, e4, 300), 0, 0, 0);
      const bool td = v != RegionVerdict::kUndecided;
      const bool bd = c.status != certify::CellStatus::kUndecided;
      if (td && bd) {
        ++both;
        const bool t = v == RegionVerdict::kTransverse;
        if (t != (c.status == certify::CellStatus::kTransverse)) {
          if (disagree++ < 5) {
            std::ostringstream os;
            os.precision(17);
            os << "eps = " << e1 << ", " << e2 << ", " << e3 << ", " << e4 << ": theorem "
               << (t ? "transverse" : "not transverse") << ", branch and bound "
               << certify::to_string(c.status);
            first_bad[chunk] = os.str();
          }
        }
      } else if (td) {
        ++theorem_only;
      } else if (bd) {
        ++bnb_only;
      } else {
        ++neither;
      }
    }
  });
  for (const auto& m : first_bad)
    if (!m.empty()) FAIL_CHECK(m);
  WARN(kSets << " random sets: both decide " << both << ", theorem only " << theorem_only
             << ", branch and bound only " << bnb_only << ", neither " << neither
             << ", disagreements " << disagree);
  CHECK(disagree == 0);
  CHECK(both > kSets / 2);
  CHECK(bnb_only == 0);
}
