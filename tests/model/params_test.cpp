// Parameter files: the shipped set loads with the paper's values; each kind of bad input gives
// one line `FILE: KEY: problem` (the CLI turns it into exit code 2, tested in checks/).
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <regex>

#include "skateproof/model/params.hpp"

using namespace skateproof;

namespace {

const std::string kGood = R"([plant]
m = 50.0
l = 0.3
J = 0.1
Jb = 3.0

[transverse]
eps1 = 0.15
eps2 = 2.0
eps3 = 0.8
eps4 = 0.64
eps5 = 0.6
eps6 = 0.6
mu = [0, 1]
sign_switch = true

[domain]
eta_bar = [-1.0, 1.0]
)";

std::string write_tmp(const std::string& text) {
  static int n = 0;
  const auto dir = std::filesystem::temp_directory_path() / "skateproof_params_test";
  std::filesystem::create_directories(dir);
  std::string name = "p";  // appended: g++ 12 -O3 warns falsely on "p" + std::string
  name += std::to_string(n++);
  name += ".toml";
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  REQUIRE(pos != std::string::npos);
  return s.replace(pos, from.size(), to);
}

// Loads `text` and returns the error line; fails the test if it loads.
std::string error_of(const std::string& text) {
  const std::string path = write_tmp(text);
  try {
    model::load_params(path);
  } catch (const InputError& e) {
    const std::string msg = e.what();
    CHECK(msg.compare(0, path.size(), path) == 0);  // starts with the file,
    CHECK(msg.compare(path.size(), 2, ": ") == 0);  // then ": "
    CHECK(msg.find('\n') == std::string::npos);     // one line
    return msg.substr(path.size() + 2);
  }
  FAIL("expected an InputError");
  return "";
}

}  // namespace

TEST_CASE("the shipped paper set loads with the paper's values", "[params]") {
  const model::Params p =
      model::load_params(SKATEPROOF_SOURCE_DIR "/data/params/paper-section5.toml");
  CHECK(p.plant.m == 50.0);
  CHECK(p.plant.l == 0.3);
  CHECK(p.plant.J == 0.1);
  CHECK(p.plant.Jb == 3.0);
  CHECK(p.transverse.eps1 == 0.15);
  CHECK(p.transverse.eps2 == 2.0);
  CHECK(p.transverse.eps3 == 0.8);
  CHECK(p.transverse.eps4 == 0.64);
  CHECK(p.transverse.eps5 == 0.6);
  CHECK(p.transverse.eps6 == 0.6);
  CHECK(p.transverse.mu == std::vector<int>{0, 1});
  CHECK(p.transverse.sign_switch);
  CHECK(p.domain.eta_lo == -1.0);
  CHECK(p.domain.eta_hi == 1.0);
  CHECK(model::condition_38(0.15, 2.0, 0.8, 0.64));
}

TEST_CASE("bad parameter files name the key and the problem", "[params]") {
  CHECK(error_of(replace(kGood, "m = 50.0\n", "")) == "plant.m: missing key");
  CHECK(error_of(kGood + "\n[extra]\n") == "extra: unknown key");
  CHECK(error_of(replace(kGood, "Jb = 3.0", "Jb = 3.0\nJx = 1")) == "plant.Jx: unknown key");
  CHECK(error_of(replace(kGood, "m = 50.0", "m = \"heavy\"")) == "plant.m: expected a number");
  CHECK(error_of(replace(kGood, "m = 50.0", "m = nan")) ==
        "plant.m: must be finite (got NaN or infinity)");
  CHECK(error_of(replace(kGood, "l = 0.3", "l = -inf")) ==
        "plant.l: must be finite (got NaN or infinity)");
  CHECK(error_of(replace(kGood, "m = 50.0", "m = 0")) == "plant.m: must be positive");
  CHECK(error_of(replace(kGood, "J = 0.1", "J = -0.1")) == "plant.J: must be positive");
  CHECK(error_of(replace(kGood, "eps3 = 0.8", "eps3 = 0.0")) ==
        "transverse.eps3: must be non-zero");
  CHECK(error_of(replace(kGood, "mu = [0, 1]", "mu = [0, 2]")) ==
        "transverse.mu: values must be 0 or 1");
  CHECK(error_of(replace(kGood, "mu = [0, 1]", "mu = []")) == "transverse.mu: must not be empty");
  CHECK(error_of(replace(kGood, "mu = [0, 1]", "mu = [0, 0]")) == "transverse.mu: duplicate value");
  CHECK(error_of(replace(kGood, "mu = [0, 1]", "mu = [1, 0, 1]")) ==
        "transverse.mu: duplicate value");
  CHECK(error_of(replace(kGood, "mu = [0, 1]", "mu = 1")) ==
        "transverse.mu: expected an array of 0 and/or 1");
  CHECK(error_of(replace(kGood, "sign_switch = true", "sign_switch = 1")) ==
        "transverse.sign_switch: expected true or false");
  CHECK(error_of(replace(kGood, "[-1.0, 1.0]", "[1.0, -1.0]")) ==
        "domain.eta_bar: reversed range (lo > hi)");
  CHECK(error_of(replace(kGood, "[-1.0, 1.0]", "[1.0]")) == "domain.eta_bar: expected [lo, hi]");
  CHECK(std::regex_search(error_of("[plant\nm = 1"),
                          std::regex("^\\(file\\): TOML syntax error at line 1")));
}

TEST_CASE("a missing file is bad input", "[params]") {
  CHECK_THROWS_AS(model::load_params("/nonexistent/p.toml"), InputError);
}

TEST_CASE("condition (38)", "[params]") {
  CHECK(model::condition_38(0.15, 2.0, 0.8, 0.64));
  CHECK(model::condition_38(-0.15, 2.0, -0.8, 0.64));      // only |ε_i| matter
  CHECK_FALSE(model::condition_38(0.15, 2.0, 0.2, 0.64));  // |ε3| ≤ (4/3)|ε1|
  // |ε4| at the threshold |ε2| / (2(3/|ε1| − 4/|ε3|)) = 2 / (2 (20 − 5)) = 1/15.
  CHECK_FALSE(model::condition_38(0.15, 2.0, 0.8, 1.0 / 15.0 * 0.999));
  CHECK(model::condition_38(0.15, 2.0, 0.8, 1.0 / 15.0 * 1.001));
}
