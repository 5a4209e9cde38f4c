// Every bound a reader sees in decimal is still a bound: each printed lower bound is <= the exact
// double it stands for, each upper bound >= it, compared exactly (GMP rationals), and no looser
// than the shown digits. Parameters and points print as the shortest decimal of their double.
// Library outputs (table CSV/Markdown, map CSV, montecarlo summary) are checked here; the
// subcommands' human output against their --json in printed_cli_test.cpp.
#include <catch2/catch.hpp>

#include <charconv>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "exact_decimal.hpp"
#include "skateproof/certify/paving.hpp"
#include "skateproof/certify/table.hpp"
#include "skateproof/cli/map_output.hpp"
#include "skateproof/cli/slice_file.hpp"
#include "skateproof/model/params.hpp"
#include "skateproof/campaign/campaign.hpp"

using namespace skateproof;
using skateproof::testing::compare_decimal;
using skateproof::testing::is_lower_bound;
using skateproof::testing::is_upper_bound;

namespace {

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == sep)
      out.emplace_back();
    else
      out.back().push_back(c);
  }
  return out;
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(' '), b = s.find_last_not_of(' ');
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

// The printed decimal is within `digits` significant digits of x: not merely a bound, but the
// nearest one at that precision (|decimal - x| < 10^(1-digits) |x|).
bool tight(const std::string& s, double x, int digits) {
  const double d = std::strtod(s.c_str(), nullptr);
  return std::fabs(d - x) <= std::pow(10.0, 1 - digits) * std::fabs(x);
}

// Reads back exactly as x (a value, not a bound).
bool exact(const std::string& s, double x) {
  double y = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), y);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && y == x;
}

const std::string kPaper = std::string(SKATEPROOF_SOURCE_DIR) + "/data/params/paper-section5.toml";

}  // namespace

TEST_CASE("exact decimal comparison", "[print]") {
  CHECK(compare_decimal("0.1", 0.1) == -1);  // 0.1 as a double is 0.1000000000000000055...
  CHECK(compare_decimal("0.1000000000000000056", 0.1) == 1);
  CHECK(compare_decimal("0.5", 0.5) == 0);
  CHECK(compare_decimal("-2.5e-3", -0.0025) == 1);  // -0.0025 is -0.00250000000000000005...
  CHECK(compare_decimal("1e300", 1e300) != 0);
  CHECK(compare_decimal("3", 3.0) == 0);
  CHECK_FALSE(compare_decimal("abc", 1.0));
  CHECK_FALSE(compare_decimal("1.5x", 1.0));
  CHECK_FALSE(compare_decimal("", 1.0));
}

TEST_CASE("table CSV and Markdown: L rounded down, U and max |det| up, parameters exact",
          "[print][table]") {
  const model::Params p = model::load_params(kPaper);
  std::vector<model::Params> sets;
  for (int mu : {0, 1}) {
    model::Params q = p;
    q.transverse.mu = {mu};
    sets.push_back(q);
  }
  certify::CertifyOptions co;
  co.max_det = true;
  co.max_seconds = 1e9;
  const auto rows = certify::build_table(sets, co);
  REQUIRE(rows.size() == 2);

  std::ostringstream csv, md;
  certify::write_csv(csv, rows, {"header"});
  certify::write_markdown(md, rows, {"header"});

  std::istringstream in(csv.str());
  std::string line;
  std::size_t r = 0;
  while (std::getline(in, line)) {
    if (line.rfind("#", 0) == 0 || line.rfind("eps1", 0) == 0) continue;
    const auto c = split(line, ',');
    REQUIRE(c.size() == 16);
    REQUIRE(r < rows.size());
    const auto& row = rows[r++];
    CHECK(exact(c[0], row.params.transverse.eps1));
    CHECK(exact(c[3], row.params.transverse.eps4));
    CHECK(exact(c[8], row.params.domain.eta_lo));
    REQUIRE(row.min_abs_lower);
    REQUIRE(row.min_abs_upper);
    REQUIRE(row.max_abs_upper);
    CHECK(is_lower_bound(c[12], *row.min_abs_lower));
    CHECK(tight(c[12], *row.min_abs_lower, 9));
    CHECK(is_upper_bound(c[13], *row.min_abs_upper));
    CHECK(tight(c[13], *row.min_abs_upper, 9));
    CHECK(is_upper_bound(c[14], *row.max_abs_upper));
    CHECK(tight(c[14], *row.max_abs_upper, 9));
  }
  CHECK(r == rows.size());

  std::istringstream mi(md.str());
  r = 0;
  while (std::getline(mi, line)) {
    if (line.rfind("| ", 0) != 0 || line.rfind("| eps1", 0) == 0) continue;
    const auto c = split(line, '|');  // "", cells..., ""
    REQUIRE(c.size() == 18);
    const auto& row = rows[r++];
    CHECK(exact(trim(c[1]), row.params.transverse.eps1));
    CHECK(is_lower_bound(trim(c[13]), *row.min_abs_lower));
    CHECK(tight(trim(c[13]), *row.min_abs_lower, 6));
    CHECK(is_upper_bound(trim(c[14]), *row.min_abs_upper));
    CHECK(is_upper_bound(trim(c[15]), *row.max_abs_upper));
  }
  CHECK(r == rows.size());
}

TEST_CASE("map CSV: margin and |det| lower bounds rounded down, cell corners exact",
          "[print][map]") {
  const certify::Slice s = cli::parse_slice(R"([slice]
x = "eps3/eps1"
x_range = [1.0, 3.0]
y = "eps4/eps2"
y_range = [0.0, 0.25]
eps1 = 0.15
eps2 = 2.0
mu = [1]
eta_bar = [-1.0, 1.0]
[refine]
initial_depth = 2
max_depth = 3
max_boxes = 5000
)",
                                            "s.toml");
  const certify::MapResult m = certify::build_map(s);
  std::istringstream in(cli::map_csv(m, {"header"}));
  std::string line;
  std::size_t i = 0, with_margin = 0;
  while (std::getline(in, line)) {
    if (line.rfind("#", 0) == 0 || line.rfind("x_lo", 0) == 0) continue;
    const auto c = split(line, ',');
    REQUIRE(c.size() == 14);
    REQUIRE(i < m.leaves.size());
    const auto& cell = m.leaves[i++];
    CHECK(exact(c[0], cell.x_lo));
    CHECK(exact(c[3], cell.y_hi));
    if (!c[7].empty()) {
      ++with_margin;
      CHECK(is_lower_bound(c[7], cell.margin));
      CHECK(tight(c[7], cell.margin, 9));
      CHECK(is_lower_bound(c[8], cell.det_lower));
      CHECK(tight(c[8], cell.det_lower, 9));
    }
  }
  CHECK(i == m.leaves.size());
  CHECK(with_margin > 0);
}

TEST_CASE("montecarlo summary: the predicted limsup is rounded up", "[print][montecarlo]") {
  // A summary as summarize() writes it, with bounds that no 4-digit decimal represents.
  nlohmann::ordered_json q;
  const double bounds[] = {0.1, 1.0 / 3.0, 2.0 / 3.0, 12345.678901};
  std::size_t k = 0;
  nlohmann::ordered_json quantities;
  for (const char* name : campaign::kQuantityNames) {
    quantities[name] = {{"predicted_upper", bounds[k++ % 4]},
                        {"claimed", true},
                        {"observed", {{"p50", 0.01}, {"max", 0.02}}},
                        {"window_ratio", {{"p50", 0.1}, {"p90", 0.2}, {"max", 0.3}}},
                        {"above_bound_within_slack", {{"runs", 0}, {"max", nullptr}}}};
  }
  nlohmann::ordered_json s = {{"campaign", "c.toml"},
                              {"hash", "0"},
                              {"description", "d"},
                              {"regime", "proven"},
                              {"reason", "r"},
                              {"nominal", true},
                              {"runs", 1},
                              {"finished", 1},
                              {"ok", 1},
                              {"budget_exhausted", 0},
                              {"nonfinite", 0},
                              {"quantities", quantities},
                              {"violations", 0},
                              {"violating_runs", nlohmann::ordered_json::array()}};
  std::ostringstream os;
  (void)campaign::print_summary(s, os);
  std::istringstream in(os.str());
  std::string line;
  std::size_t seen = 0;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string name, upper;
    ls >> name >> upper;
    for (std::size_t j = 0; j < campaign::kQuantityNames.size(); ++j)
      if (name == campaign::kQuantityNames[j]) {
        ++seen;
        CHECK(is_upper_bound(upper, bounds[j % 4]));
        CHECK(tight(upper, bounds[j % 4], 4));
      }
  }
  CHECK(seen == campaign::kQuantityNames.size());
}
