// What `simulate --validated` writes (validated/band.hpp, docs/simulate-csv.md#validated): the
// CSV's decimals enclose the binary bounds (decided exactly with GMP), and the command's CSV on
// the Sec. V scenario on model (10) over [0, 0.02] s is well formed, its bounds ordered, and the
// float run's samples at the same times lie inside the band.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli/exact_decimal.hpp"
#include "skateproof/io/decimal.hpp"
#include "skateproof/io/files.hpp"
#include "skateproof/io/process.hpp"
#include "skateproof/validated/band.hpp"

namespace fs = std::filesystem;
namespace v = skateproof::validated;
using skateproof::Interval;
using skateproof::testing::compare_decimal;
using skateproof::testing::is_lower_bound;
using skateproof::testing::is_upper_bound;

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
  return out;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) out.push_back(l);
  return out;
}

}  // namespace

TEST_CASE("the band's decimals are rounded outward: each encloses its binary bound") {
  // Doubles whose 17-digit nearest decimal lies above them (0.1, 1/3 + …) and below them (2/3,
  // 1e-14·π, −0.1), so rounding to nearest would fail one of the two directions on some of them.
  const std::vector<double> values = {0.1,          1.0 / 3.0,       2.0 / 3.0,          -0.1,
                                      1e-14 * M_PI, -1.000000000004, 1.0000000651082162, 0.0,
                                      5e-324,       -7.25e-20};
  int nearest_above = 0, nearest_below = 0;
  for (double x : values) {
    const auto c = compare_decimal(skateproof::io::nearest(x, 17), x);
    REQUIRE(c);
    nearest_above += *c > 0;
    nearest_below += *c < 0;
  }
  REQUIRE(nearest_above > 0);  // the test discriminates: nearest rounding would break it
  REQUIRE(nearest_below > 0);
  for (std::size_t k = 0; k < values.size(); ++k) {
    v::BandRow r;
    r.t0 = r.t1 = 0.01 * double(k);
    // Each value as a lower and as an upper bound, in every quantity's column.
    for (int i = 0; i < v::kBandQuantities; ++i) {
      const double a = values[(k + std::size_t(i)) % values.size()];
      const double b = values[(k + std::size_t(i) + 3) % values.size()];
      r.q[std::size_t(i)] = Interval(std::min(a, b), std::max(a, b));
    }
    r.pose_width = std::fabs(values[k]);
    const std::vector<std::string> f = split(v::band_csv_row(r));
    REQUIRE(f.size() == std::size_t(3 + 2 * v::kBandQuantities));
    CHECK(std::stod(f[0]) == r.t0);  // times are exact (shortest round trip)
    for (int i = 0; i < v::kBandQuantities; ++i) {
      INFO("row " << k << ", quantity " << v::kBandNames[std::size_t(i)]);
      CHECK(is_lower_bound(f[std::size_t(2 + 2 * i)], r.q[std::size_t(i)].lower()));
      CHECK(is_upper_bound(f[std::size_t(3 + 2 * i)], r.q[std::size_t(i)].upper()));
    }
    CHECK(is_upper_bound(f.back(), r.pose_width));
  }
}

TEST_CASE("simulate --validated writes the band, and the float run lies inside it") {
  const std::string src = SKATEPROOF_SOURCE_DIR, bin = SKATEPROOF_BINARY;
  const fs::path work = fs::path(SKATEPROOF_WORK_DIR) / "band-cli";
  fs::remove_all(work);
  fs::create_directories(work);
  const std::string scenario = src + "/tests/validated/section5-model10.toml";
  REQUIRE(skateproof::io::run_program({bin, "simulate", scenario, "--validated", "--t-end", "0.02",
                                       "--out", (work / "v").string()}) == 0);
  // The float run at tolerances 1e-14 (the scenario's are 1e-11, whose error, 1.7e-17 rad in
  // θ at t = 0.01 s, is wider than the band there: 4.6e-19 rad): the scenario with its paths
  // made absolute and its tolerances tightened.
  std::string text = skateproof::io::read_file(scenario);
  for (const auto& [from, to] :
       std::map<std::string, std::string>{{"\"../../data/", "\"" + src + "/data/"},
                                          {"abs_tol = 1e-11", "abs_tol = 1e-14"},
                                          {"rel_tol = 1e-11", "rel_tol = 1e-14"}}) {
    for (std::size_t at; (at = text.find(from)) != std::string::npos;)
      text.replace(at, from.size(), to);
  }
  REQUIRE(text.find("abs_tol = 1e-14") != std::string::npos);
  skateproof::io::write_file_atomic((work / "tight.toml").string(), text);
  REQUIRE(skateproof::io::run_program({bin, "simulate", (work / "tight.toml").string(), "--t-end",
                                       "0.02", "--no-plots", "--out", (work / "f").string()}) == 0);

  const std::vector<std::string> band =
      lines_of(skateproof::io::read_file((work / "v/enclosure.csv").string()));
  REQUIRE(band.size() == 6);  // header, samples at 0, 0.01, 0.02 and the two cells between
  CHECK(band[0] == v::band_csv_header());
  CHECK(band[0].rfind("t0 [s],t1 [s],x_lo [m],x_hi [m],", 0) == 0);
  // The float run's samples (side 0) by time: x, y, theta, x_r, y_r, gt1..3 by name.
  const std::vector<std::string> flt =
      lines_of(skateproof::io::read_file((work / "f/timeseries.csv").string()));
  const std::vector<std::string> head = split(flt.at(0));
  std::vector<std::size_t> col;
  for (int i = 0; i < v::kBandQuantities; ++i) {
    const std::string name =
        std::string(v::kBandNames[std::size_t(i)]) + " [" + v::kBandUnits[std::size_t(i)] + "]";
    std::size_t c = 0;
    while (c < head.size() && head[c] != name) ++c;
    REQUIRE(c < head.size());
    col.push_back(c);
  }
  std::map<double, std::vector<double>> at;
  for (std::size_t k = 1; k < flt.size(); ++k) {
    const std::vector<std::string> f = split(flt[k]);
    std::vector<double> q;
    for (std::size_t c : col) q.push_back(std::stod(f.at(c)));
    at[std::stod(f.at(0))] = q;
  }
  REQUIRE(at.size() == 3);
  // The float CSV prints 12 significant digits (|printed − value| ≤ 5e-12 |value|) and the
  // float run at 1e-14 lies within 1.1e-14 of the enclosure (tests/validated/closed_loop_test:
  // the distance scales with the float tolerance); 1e-13 absolute leaves a factor 9. The
  // quantities move by far more between samples (x by 5.6e-8 m, θ by 2e-10 rad from 0.01 to
  // 0.02 s), so a band on the wrong row or column fails.
  const auto inside = [](double f, const Interval& b) {
    const double tol = 5e-12 * std::fabs(f) + 1e-13;
    return b.lower() - tol <= f && f <= b.upper() + tol;
  };
  double last_sample = -1;
  int samples = 0, cells = 0;
  for (std::size_t k = 1; k < band.size(); ++k) {
    INFO(band[k]);
    const std::vector<std::string> f = split(band[k]);
    REQUIRE(f.size() == std::size_t(3 + 2 * v::kBandQuantities));
    const double t0 = std::stod(f[0]), t1 = std::stod(f[1]);
    REQUIRE(t0 <= t1);
    // Rows alternate: a sample, the cell from it to the next sample, that sample, ...
    CHECK((t0 == t1) == (k % 2 == 1));
    if (t0 == t1) {
      CHECK(t0 == 0.01 * double(samples));  // the float run's grid t_start + k · sample
      last_sample = t0;
      ++samples;
    } else {
      CHECK(t0 == last_sample);
      ++cells;
    }
    std::vector<Interval> q;
    for (int i = 0; i < v::kBandQuantities; ++i) {
      const double lo = std::stod(f[std::size_t(2 + 2 * i)]);
      const double hi = std::stod(f[std::size_t(3 + 2 * i)]);
      REQUIRE(lo <= hi);
      q.push_back(Interval(lo, hi));
    }
    const double w = std::stod(f.back());
    CHECK(w >= 0);
    // The pose width is the widest of a sample's x, y, θ: up to the decimals' outward rounding,
    // which widens each by at most 2 units of the 17th digit (|x|, |y| ≈ 1 here).
    if (t0 == t1) CHECK(w >= std::max({width(q[0]), width(q[1]), width(q[2])}) - 2e-16 * 2);
    // The float samples at the row's times lie in it (a cell: at both of its ends).
    for (double t : {t0, t1}) {
      REQUIRE(at.count(t) == 1);
      for (int i = 0; i < v::kBandQuantities; ++i) {
        INFO("t = " << t << ", " << v::kBandNames[std::size_t(i)] << " float "
                    << at[t][std::size_t(i)]);
        CHECK(inside(at[t][std::size_t(i)], q[std::size_t(i)]));
      }
    }
  }
  CHECK(samples == 3);
  CHECK(cells == 2);
  if (skateproof::io::gnuplot_available())
    for (const char* fig : {"fig3a_trajectory_band", "fig3b_pose_errors_band", "pose_width"})
      for (const char* ext : {".png", ".svg"})
        CHECK(fs::exists(work / "v" / (fig + std::string(ext))));
}

TEST_CASE("simulate --validated on a scenario it does not cover writes nothing") {
  const std::string src = SKATEPROOF_SOURCE_DIR, bin = SKATEPROOF_BINARY;
  const fs::path out = fs::path(SKATEPROOF_WORK_DIR) / "band-refused";
  fs::remove_all(out);
  CHECK(skateproof::io::run_program({bin, "simulate",
                                     src + "/data/scenarios/paper-section5-nominal.toml",
                                     "--validated", "--out", out.string()}) == 2);
  CHECK(!fs::exists(out));  // refused before the output folder is prepared
}
