// Grid expansion and table formatting: src/skateproof/model/grid.hpp,
// src/skateproof/certify/table.hpp.
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "skateproof/model/grid.hpp"
#include "skateproof/certify/table.hpp"

using namespace skateproof;
using certify::TableRow;

namespace {
const char* kPlant = "[plant]\nm = 50.0\nl = 0.3\nJ = 0.1\nJb = 3.0\n";
std::string grid(const std::string& body) { return std::string(kPlant) + "[grid]\n" + body; }
const char* kRest = "eps5 = 0.6\neps6 = 0.6\nmu = [0, 1]\neta_bar = [-1.0, 1.0]\n";
}  // namespace

TEST_CASE("grid: product in fixed order, ranges include both ends", "[io][grid]") {
  const auto sets = model::parse_grid(
      grid("eps1 = [0.1, 0.2]\neps2 = {start = 1.0, stop = 2.0, count = 3}\neps3 = 0.8\n"
           "eps4 = 0.64\n" +
           std::string(kRest)),
      "g.toml");
  REQUIRE(sets.size() == 2 * 3 * 2);
  // eps1 outermost, mu innermost here (single eta range).
  CHECK(sets[0].transverse.eps1 == 0.1);
  CHECK(sets[0].transverse.eps2 == 1.0);
  CHECK(sets[0].transverse.mu == std::vector<int>{0});
  CHECK(sets[1].transverse.mu == std::vector<int>{1});
  CHECK(sets[2].transverse.eps2 == 1.5);
  CHECK(sets[5].transverse.eps2 == 2.0);  // the stop value exactly, not start + 2 * step
  CHECK(sets[6].transverse.eps1 == 0.2);
  CHECK(sets[11].source == "g.toml#11");
  CHECK(sets[0].plant.Jb == 3.0);
  CHECK(sets[0].domain.eta_lo == -1.0);
  CHECK(sets[0].domain.eta_hi == 1.0);
  CHECK_FALSE(sets[0].transverse.sign_switch);
}

TEST_CASE("grid: list of eta_bar ranges is the innermost axis", "[io][grid]") {
  const auto sets = model::parse_grid(
      grid("eps1 = 0.15\neps2 = 2\neps3 = 0.8\neps4 = 0.64\neps5 = 0.6\neps6 = 0.6\nmu = 1\n"
           "sign_switch = true\neta_bar = [[-1, 1], [-0.5, 0.25]]\n"),
      "g.toml");
  REQUIRE(sets.size() == 2);
  CHECK(sets[1].domain.eta_lo == -0.5);
  CHECK(sets[1].domain.eta_hi == 0.25);
  CHECK(sets[1].transverse.sign_switch);
}

TEST_CASE("grid: bad input is one line FILE: KEY: problem", "[io][grid]") {
  auto msg = [](const std::string& text) {
    try {
      model::parse_grid(text, "g.toml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string e = "eps2 = 2\neps3 = 0.8\neps4 = 0.64\n" + std::string(kRest);
  CHECK(msg(grid("eps1 = 0\n" + e)) == "g.toml: grid.eps1: must be non-zero");
  CHECK(msg(grid("eps1 = []\n" + e)) == "g.toml: grid.eps1: empty list");
  CHECK(msg(grid("eps1 = {start = 1, stop = 2}\n" + e)) == "g.toml: grid.eps1.count: missing key");
  CHECK(msg(grid("eps1 = 0.1\neps7 = 1\n" + e)) == "g.toml: grid.eps7: unknown key");
  CHECK(msg(grid("eps1 = \"x\"\n" + e)) == "g.toml: grid.eps1: expected a number");
  CHECK(msg(grid("eps1 = 0.1\neps2 = 2\neps3 = 0.8\neps4 = 0.64\neps5 = 0.6\neps6 = 0.6\n"
                 "mu = [2]\neta_bar = [-1, 1]\n")) == "g.toml: grid.mu: each value must be 0 or 1");
  CHECK(msg(grid("eps1 = 0.1\neps2 = 2\neps3 = 0.8\neps4 = 0.64\neps5 = 0.6\neps6 = 0.6\n"
                 "mu = 0\neta_bar = [1, -1]\n")) == "g.toml: grid.eta_bar: needs lo <= hi");
  // A repeated value of an axis (mu, an eps, an eta_bar range) would repeat its sets.
  const std::string six = "eps1 = 0.1\neps2 = 2\neps3 = 0.8\neps4 = 0.64\neps5 = 0.6\neps6 = 0.6\n";
  CHECK(msg(grid(six + "mu = [0, 0]\neta_bar = [-1, 1]\n")) ==
        "g.toml: grid.mu: duplicate value 0 (each value at most once)");
  CHECK(msg(grid(six + "mu = [1, 0, 1]\neta_bar = [-1, 1]\n")) ==
        "g.toml: grid.mu: duplicate value 1 (each value at most once)");
  CHECK(msg(grid(six + "mu = {start = 1, stop = 1, count = 2}\neta_bar = [-1, 1]\n")) ==
        "g.toml: grid.mu: duplicate value 1 (each value at most once)");
  CHECK(msg(grid("eps1 = [0.1, 0.2, 0.1]\n" + e)) ==
        "g.toml: grid.eps1: duplicate value 0.1 (each value at most once)");
  CHECK(msg(grid(six + "mu = 0\neta_bar = [[-1, 1], [0, 1], [-1, 1]]\n")) ==
        "g.toml: grid.eta_bar[2]: the same range as grid.eta_bar[0] (each range at most once)");
  CHECK(msg("[grid]\n") == "g.toml: plant: missing table");
  CHECK(msg(grid("eps1 = {start = 0.1, stop = 1, count = 100000}\n"
                 "eps2 = {start = 1, stop = 2, count = 100000}\neps3 = 0.8\neps4 = 0.64\n" +
                 std::string(kRest))) == "g.toml: grid: more than 1000000 sets");
}

TEST_CASE("table: CSV columns, empty cells for what is not proven, no wall time", "[io][table]") {
  certify::TableRow a;
  a.params.transverse = {0.15, 2, 0.8, 0.64, 0.6, 0.6, {1}, true};
  a.params.domain = {-1, 1};
  a.condition_38 = true;
  a.verdict = "certified";
  a.min_abs_lower = 0.00325;
  a.min_abs_upper = 0.0032912;
  a.boxes = 1234;
  a.seconds = 0.05;
  certify::TableRow b = a;
  b.verdict = "violated";
  b.condition_38 = false;
  b.min_abs_lower.reset();
  b.min_abs_upper = 0.0;
  std::ostringstream os;
  certify::write_csv(os, {a, b}, {"hello"});
  // Bounds are rounded outward at the shown digits (9 in CSV, 6 in Markdown): the double 0.00325
  // is 0.0032499999999999998508..., so L shows as 0.00324999999; the double 0.0032912 is
  // 0.0032912000000000002017..., so U shows as 0.00329120001 (Markdown: 0.00324999, 0.00329121).
  // Parameters show as the shortest decimal of their double.
  CHECK(os.str() ==
        "# hello\n"
        "eps1,eps2,eps3,eps4,eps5,eps6,mu,sign_switch,eta_lo,eta_hi,condition_38,verdict,L,U,"
        "max_abs_det,boxes\n"
        "0.15,2,0.8,0.64,0.6,0.6,1,yes,-1,1,yes,certified,0.00324999999,0.00329120001,,1234\n"
        "0.15,2,0.8,0.64,0.6,0.6,1,yes,-1,1,no,violated,,0,,1234\n");
  std::ostringstream md;
  certify::write_markdown(md, {a}, {"hello"});
  CHECK(md.str().find("| 0.15 | 2 | 0.8 | 0.64 | 0.6 | 0.6 | 1 | yes | -1 | 1 | yes | certified | "
                      "0.00324999 | 0.00329121 |  | 1234 |") != std::string::npos);
}

TEST_CASE("table: a row survives its MPI wire format field for field", "[io][table][wire]") {
  model::Params p;
  p.source = "g.toml#3";
  p.transverse.eps1 = 0.15;
  // Positional aggregate initialisation: with -Wextra (missing-field-initializers) and -Werror,
  // a field added to TableRow and not here breaks the build, so this test names every field;
  // the defaulted operator== compares every field too. Each value is not the default and not
  // a decimal (the bits must come back exactly).
  const TableRow r{p, true, "certified", 0.1 / 3, std::nextafter(0.2, 1.0), -1.0 / 7, 1234567, 0.3};
  const std::string w = certify::to_wire(r);
  CHECK(certify::table_row_from_wire(w, p) == r);
  TableRow absent = r;
  absent.min_abs_lower.reset();
  absent.max_abs_upper.reset();
  CHECK(certify::table_row_from_wire(certify::to_wire(absent), p) == absent);
  CHECK_THROWS_AS(certify::table_row_from_wire(w + " 1", p), std::logic_error);       // left over
  CHECK_THROWS_AS(certify::table_row_from_wire("1 certified", p), std::logic_error);  // short
}
