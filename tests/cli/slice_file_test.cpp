// The slice file of `skateproof map` (src/skateproof/cli/slice_file.hpp): fields, and every
// bad input as one line `FILE: KEY: problem`.
#include "skateproof/cli/slice_file.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "skateproof/certify/paving.hpp"
#include "skateproof/io/error.hpp"
#include "support/slice_text.hpp"

using namespace skateproof;

namespace {

const std::string kSlices = std::string(SKATEPROOF_SOURCE_DIR) + "/data/slices/";

using test::kSlice;

std::string msg(const std::string& text) {
  try {
    cli::parse_slice(text, "s.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  REQUIRE(p != std::string::npos);
  return s.replace(p, from.size(), to);
}

}  // namespace

TEST_CASE("slice file: fields", "[io][slice]") {
  const certify::Slice s = cli::parse_slice(kSlice, "s.toml");
  CHECK(s.x.num == 3);
  CHECK(s.x.den == 1);
  CHECK(s.y.num == 4);
  CHECK(s.y.den == 2);
  CHECK(s.x.lo == 1.0);
  CHECK(s.y.hi == 0.25);
  CHECK(s.eps[0] == 0.15);
  CHECK(s.eps[1] == 2.0);
  CHECK(s.mu == std::vector<int>{0, 1});
  CHECK(s.sign_switch);
  CHECK(s.max_depth == 4);
  const auto e = certify::slice_eps(s, 2.0, 0.25);
  CHECK(e[2] == 0.3);  // ε3 = x·ε1
  CHECK(e[3] == 0.5);  // ε4 = y·ε2
  const certify::Slice p = cli::parse_slice(replace(kSlice, "\"eps3/eps1\"", "\"eps3\""), "s.toml");
  CHECK(p.x.num == 3);
  CHECK(p.x.den == 0);
  CHECK(certify::slice_eps(p, 2.0, 0.25)[2] == 2.0);  // a plain axis sets ε3 itself
}

TEST_CASE("slice file: bad input is one line FILE: KEY: problem", "[io][slice]") {
  CHECK(msg(replace(kSlice, "[refine]", "colour = 1\n[refine]")) ==
        "s.toml: slice.colour: unknown key");
  CHECK(msg(std::string(kSlice) + "[extra]\n") == "s.toml: extra: unknown key");
  CHECK(msg(replace(kSlice, "max_boxes = 5000", "max_boxes = 5000\nspeed = 2")) ==
        "s.toml: refine.speed: unknown key");
  CHECK(msg(replace(kSlice, "eps1 = 0.15", "eps1 = \"0.15\"")) ==
        "s.toml: slice.eps1: expected a number");
  CHECK(msg(replace(kSlice, "max_depth = 4", "max_depth = 4.5")) ==
        "s.toml: refine.max_depth: expected an integer");
  CHECK(msg(replace(kSlice, "x_range = [1.0, 3.0]", "x_range = [3.0, 1.0]")) ==
        "s.toml: slice.x_range: needs lo < hi");
  CHECK(msg(replace(kSlice, "y_range = [0.0, 0.25]", "y_range = [0.5, 0.5]")) ==
        "s.toml: slice.y_range: needs lo < hi");
  CHECK(msg(replace(kSlice, "eta_bar = [-1.0, 1.0]", "eta_bar = [1.0, -1.0]")) ==
        "s.toml: slice.eta_bar: needs lo <= hi");
  CHECK(msg(replace(kSlice, "max_depth = 4", "max_depth = 0")) ==
        "s.toml: refine.max_depth: expected an integer in [1, 20]");
  CHECK(msg(replace(kSlice, "max_depth = 4", "max_depth = -3")) ==
        "s.toml: refine.max_depth: expected an integer in [1, 20]");
  CHECK(msg(replace(kSlice, "initial_depth = 2", "initial_depth = -1")) ==
        "s.toml: refine.initial_depth: expected an integer in [0, 10]");
  CHECK(msg(replace(kSlice, "initial_depth = 2", "initial_depth = 5")) ==
        "s.toml: refine.initial_depth: exceeds refine.max_depth");
  CHECK(msg(replace(kSlice, "max_boxes = 5000", "max_boxes = 0")) ==
        "s.toml: refine.max_boxes: must be positive");
  CHECK(msg(replace(kSlice, "\"eps3/eps1\"", "\"eps7\""))
            .rfind("s.toml: slice.x: expected \"epsI\"", 0) == 0);
  CHECK(msg(replace(kSlice, "\"eps3/eps1\"", "\"eps3/eps3\"")) ==
        "s.toml: slice.x: a ratio of an eps to itself");
  CHECK(msg(replace(kSlice, "\"eps4/eps2\"", "\"eps4/eps3\"")) ==
        "s.toml: slice.y: denominator eps3 must be a fixed parameter, not an axis");
  CHECK(msg(replace(kSlice, "\"eps4/eps2\"", "\"eps3\"")) ==
        "s.toml: slice.y: sets eps3 like slice.x");
  CHECK(msg(replace(kSlice, "eps1 = 0.15", "eps1 = 0.15\neps3 = 1")) ==
        "s.toml: slice.eps3: set by an axis; remove it");
  CHECK(msg(replace(kSlice, "eps2 = 2.0\n", "")) == "s.toml: slice.eps2: missing key");
  CHECK(msg(replace(kSlice, "eps2 = 2.0", "eps2 = 0")) == "s.toml: slice.eps2: must be non-zero");
  CHECK(msg(replace(kSlice, "mu = [0, 1]", "mu = [2]")) ==
        "s.toml: slice.mu: each value must be 0 or 1");
  CHECK(msg(replace(kSlice, "sign_switch = true", "sign_switch = 1")) ==
        "s.toml: slice.sign_switch: expected true or false");
  CHECK(msg("[slice\n").rfind("s.toml: (file): TOML syntax error at line 1", 0) == 0);
  CHECK_THROWS_AS(cli::load_slice(kSlices + "does-not-exist.toml"), InputError);
}
