// The subcommands' human output against their own --json: every decimal printed after ">=",
// "<=", "attained", "upper" or as an interval "[lo, hi]" must be the outward rounding, at its
// shown digits, of an exact double that --json reports (a lower bound <= it, an upper bound >=
// it, compared exactly with GMP, and within the shown digits). A bound printed to nearest, or a
// bound the JSON does not carry, fails. The skateproof binary is run with an argument vector.
#include <catch2/catch.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <regex>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>

#include "exact_decimal.hpp"

using skateproof::testing::is_lower_bound;
using skateproof::testing::is_upper_bound;

namespace {

const std::string kSrc = SKATEPROOF_SOURCE_DIR;

struct Run {
  int code = -1;
  std::string out;
};

// Runs the binary with these arguments from the source directory; stdout captured.
Run run(const std::vector<std::string>& args) {
  int fd[2];
  REQUIRE(::pipe(fd) == 0);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    ::dup2(fd[1], 1);
    ::close(fd[0]);
    ::close(fd[1]);
    if (::chdir(kSrc.c_str()) != 0) ::_exit(127);
    std::vector<char*> argv;
    std::string bin = SKATEPROOF_BINARY;
    argv.push_back(bin.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(bin.c_str(), argv.data());
    ::_exit(127);
  }
  ::close(fd[1]);
  Run r;
  char buf[4096];
  for (ssize_t n; (n = ::read(fd[0], buf, sizeof buf)) > 0;) r.out.append(buf, std::size_t(n));
  ::close(fd[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

void numbers(const nlohmann::json& j, std::vector<double>& out) {
  if (j.is_number()) out.push_back(j.get<double>());
  if (j.is_structured())
    for (const auto& e : j) numbers(e, out);
}

int significant_digits(const std::string& s) {
  int n = 0;
  bool leading = true;
  for (char c : s) {
    if (c == 'e' || c == 'E') break;
    if (c < '0' || c > '9') continue;
    if (leading && c == '0') continue;
    leading = false;
    ++n;
  }
  return std::max(n, 1);
}

bool within_digits(const std::string& s, double v) {
  const double d = std::strtod(s.c_str(), nullptr);
  return std::fabs(d - v) <= std::pow(10.0, 1 - significant_digits(s)) * std::fabs(v) * 1.000001;
}

struct Printed {
  std::string text;
  bool lower;
};

// The bounds a human reads in `text`.
std::vector<Printed> printed_bounds(const std::string& text) {
  const std::string num = R"((-?[0-9]+(?:\.[0-9]+)?(?:e[-+]?[0-9]+)?))";
  std::vector<Printed> out;
  const std::vector<std::pair<std::regex, bool>> single{{std::regex(">= " + num), true},
                                                        {std::regex("<= " + num), false},
                                                        {std::regex("attained " + num), true},
                                                        {std::regex("upper " + num), false}};
  for (const auto& [re, lower] : single)
    for (std::sregex_iterator it(text.begin(), text.end(), re), end; it != end; ++it)
      out.push_back({(*it)[1].str(), lower});
  const std::regex interval(R"(\[)" + num + ", " + num + R"(\])");
  for (std::sregex_iterator it(text.begin(), text.end(), interval), end; it != end; ++it) {
    out.push_back({(*it)[1].str(), true});
    out.push_back({(*it)[2].str(), false});
  }
  return out;
}

// Each printed bound is the outward rounding of some exact value of the JSON.
void check_against_json(const std::string& human, const std::string& json) {
  std::vector<double> values;
  numbers(nlohmann::json::parse(json), values);
  const auto bounds = printed_bounds(human);
  CHECK(bounds.size() >= 3);
  for (const Printed& b : bounds) {
    bool found = false;
    for (double v : values)
      if (std::isfinite(v) && within_digits(b.text, v) &&
          (b.lower ? is_lower_bound(b.text, v) : is_upper_bound(b.text, v)))
        found = true;
    INFO((b.lower ? "lower bound " : "upper bound ") << b.text << " in:\n" << human);
    CHECK(found);
  }
}

}  // namespace

TEST_CASE("certify: printed bounds are outward roundings of the --json values",
          "[print][cli][slow]") {
  const std::string params = "data/params/paper-section5.toml";
  const Run human = run({"certify", params});
  const Run json = run({"certify", params, "--json"});
  REQUIRE(human.code == 0);
  REQUIRE(json.code == 0);
  check_against_json(human.out, json.out);
}

TEST_CASE("bounds: printed bounds are outward roundings of the --json values",
          "[print][cli][slow]") {
  const std::vector<std::string> a{"bounds", "data/params/proven-regime.toml", "--reference",
                                   "data/bounds/proven-regime.toml"};
  const Run human = run(a);
  std::vector<std::string> aj = a;
  aj.push_back("--json");
  const Run json = run(aj);
  REQUIRE(human.code == 0);
  REQUIRE(json.code == 0);
  check_against_json(human.out, json.out);
}

TEST_CASE("the check on this test itself: a bound rounded to nearest is caught", "[print][cli]") {
  // 0.0032613575... is L; 0.00326136 (nearest at 6 digits) is above it, 0.00326135 below.
  const std::string json = R"({"L": 0.0032613575293217, "U": 0.0032927})";
  std::vector<double> values;
  numbers(nlohmann::json::parse(json), values);
  const auto ok = printed_bounds("min |det| >= 0.00326135, U <= 0.003293");
  const auto bad = printed_bounds("min |det| >= 0.00326136");
  REQUIRE(ok.size() == 2);
  REQUIRE(bad.size() == 1);
  const auto matches = [&](const Printed& b) {
    for (double v : values)
      if (within_digits(b.text, v) &&
          (b.lower ? is_lower_bound(b.text, v) : is_upper_bound(b.text, v)))
        return true;
    return false;
  };
  CHECK(matches(ok[0]));
  CHECK(matches(ok[1]));
  CHECK_FALSE(matches(bad[0]));
}
