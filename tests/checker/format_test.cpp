// The writer (certify/certificate.cpp) against the checker's strict reader: round trip,
// canonical spellings, truncation, hashes and staleness, exit codes.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "skateproof/certify/certificate.hpp"
#include "skateproof/checker/reader.hpp"
#include "skateproof/io/hash.hpp"
#include "skateproof/checker/verify.hpp"
#include "skateproof/model/params.hpp"
#include "scaffold.hpp"

namespace {

namespace fs = std::filesystem;
using namespace skateproof;

const std::string kSmall =
    std::string(SKATEPROOF_SOURCE_DIR) + "/tests/checker/data/small-domain.toml";

fs::path temp_dir() {
  const fs::path d =
      fs::temp_directory_path() / ("skateproof-checker-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

// A tiny but genuine certificate (test scaffolding, see scaffold.hpp) for format tests.
const std::string& tiny_text() {
  static const std::string text = [] {
    const model::Params p = model::load_params(kSmall);
    return certificate_text(p, test::slurp(kSmall), test::scaffold_cases(p, 3, 0, 1e-9, 0.3));
  }();
  return text;
}

checker::VerifyReport verify(const std::string& text, const std::string& params = "") {
  checker::VerifyOptions o;
  o.params_file = params;
  return checker::verify_certificate_text(text, o);
}

std::string replace_line(std::string text, const std::string& prefix, const std::string& line) {
  const std::size_t a = text.find("\n" + prefix) + 1;
  const std::size_t b = text.find('\n', a);
  return text.replace(a, b - a, line);
}

}  // namespace

TEST_CASE("format: the writer's output is read back exactly and is valid", "[checker]") {
  const model::Params p = model::load_params(kSmall);
  const auto cases = test::scaffold_cases(p, 3, 0, 1e-9, 0.3);
  const fs::path file = temp_dir() / "tiny.cert";
  write_certificate(file.string(), p, test::slurp(kSmall), cases);
  CHECK_FALSE(fs::exists(file.string() + ".tmp"));
  const std::string text = test::slurp(file.string());
  CHECK(text == tiny_text());
  const checker::Certificate c = checker::parse_certificate(text);
  CHECK(c.eps[0] == p.transverse.eps1);
  CHECK(c.eps[3] == p.transverse.eps4);
  CHECK(c.eta_lo == p.domain.eta_lo);
  CHECK(c.eta_hi == p.domain.eta_hi);
  CHECK(c.mu == p.transverse.mu);
  CHECK(c.params_file_hash == checker::fnv1a64(test::slurp(kSmall)));
  CHECK(c.params_values_hash == c.values_hash_computed);
  REQUIRE(c.cases.size() == cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i) {
    CHECK(c.cases[i].cells.size() == cases[i].boxes.size());
    CHECK(c.cases[i].L == cases[i].L);
  }
  const auto rep = verify(text, kSmall);
  INFO(rep.reason);
  CHECK(rep.exit_code == 0);
  CHECK(rep.L > 0);
  // The checker's own FNV-1a agrees with the writer's (same published algorithm) and with
  // the reference value of FNV-1a 64 for "a".
  CHECK(checker::fnv1a64("a") == 0xaf63dc4c8601ec8cULL);
  CHECK(io::fnv1a64("a") == 0xaf63dc4c8601ec8cULL);
}

TEST_CASE("format: strict syntax", "[checker]") {
  const std::string& t = tiny_text();
  auto rejected = [](const std::string& text, const char* why) {
    const auto rep = verify(text);
    INFO(rep.reason);
    CHECK(rep.exit_code == 1);
    CHECK_THAT(rep.reason, Catch::Contains(why));
  };
  rejected(t.substr(0, t.size() - 1), "truncated");
  rejected(t + "x\n", "after 'end'");
  rejected(replace_line(t, "result L", "result L  0x1p-7"), "empty token");
  rejected(replace_line(t, "param transverse.eps1", "param transverse.eps1 0x1.33333333333330p-3"),
           "canonical");
  rejected(replace_line(t, "param transverse.eps1", "param transverse.eps1 0.15"), "canonical");
  rejected(replace_line(t, "result L", "result L nan"), "canonical");
  rejected(replace_line(t, "cases", "cases 04"), "canonical decimal");
  std::string crlf = t;
  crlf.insert(crlf.find('\n', crlf.find("claim")), "\r");
  rejected(crlf, "non-printable");
  // Boxes declared but missing, or more boxes than declared.
  const std::size_t c0 = t.find("\ncase 0 ") + 1;
  const std::size_t n0 = t.find('\n', c0);
  std::string line = t.substr(c0, n0 - c0);
  const std::size_t k = line.rfind(' ');
  const long n = std::stol(line.substr(k + 1));
  rejected(std::string(t).replace(c0, n0 - c0, line.substr(0, k + 1) + std::to_string(n + 1)),
           "format");
  rejected(std::string(t).replace(c0, n0 - c0, line.substr(0, k + 1) + std::to_string(n - 1)),
           "format");
}

TEST_CASE("format: not a certificate, unreadable, stale parameters", "[checker]") {
  CHECK(verify("hello\n").exit_code == 2);
  CHECK(verify("skateproof-certificate 2\n").exit_code == 2);
  CHECK(verify("").exit_code == 2);
  checker::VerifyOptions o;
  CHECK(checker::verify_certificate_file("/nonexistent/x.cert", o).exit_code == 2);
  // Staleness: the same values from a file with a different text. The certificate is about
  // the values, so it still holds; the changed hash is only noted.
  const fs::path edited = temp_dir() / "edited.toml";
  {
    std::ofstream out(edited);
    out << test::slurp(kSmall) << "# edited\n";
  }
  auto rep = verify(tiny_text(), edited.string());
  CHECK(rep.exit_code == 0);
  CHECK_THAT(rep.note, Catch::Contains("stale file hash"));
  CHECK(verify(tiny_text(), kSmall).note.empty());
  rep = verify(tiny_text(), "/nonexistent/params.toml");
  CHECK(rep.exit_code == 2);
}

TEST_CASE("format: atomic write", "[checker]") {
  const model::Params p = model::load_params(kSmall);
  CHECK_THROWS_AS(write_certificate("/nonexistent-dir/x.cert", p, "", {}), InputError);
  CHECK_FALSE(fs::exists("/nonexistent-dir/x.cert.tmp"));
  CaseCertificate bad{0, 1, 1, 1, 1, {CertBox{{33, 0, 0}, {0, 0, 0}, 1.0}}};
  CHECK_THROWS_AS(certificate_text(p, "", {bad}), std::invalid_argument);
}
