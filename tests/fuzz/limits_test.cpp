// Every reader's size limit ends in a clear error (InputError, or exit 2 for a certificate), not
// in an allocation: the limits of docs/fuzzing.md.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "harness.hpp"
#include "skateproof/checker/reader.hpp"
#include "skateproof/checker/verify.hpp"
#include "skateproof/model/params.hpp"
#include "skateproof/campaign/campaign.hpp"
#include "skateproof/sim/report.hpp"

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string write(const std::string& name, const std::string& text) {
  return skateproof::fuzz::write_input(name, reinterpret_cast<const std::uint8_t*>(text.data()),
                                       text.size());
}

}  // namespace

TEST_CASE("a certificate beyond 2^20 boxes is refused before its boxes are read", "[fuzz]") {
  std::string text = slurp(SKATEPROOF_SOURCE_DIR "/proofs/certificates/paper-section5.cert");
  const std::size_t at = text.find("boxes 568\n");
  REQUIRE(at != std::string::npos);
  const std::size_t n = skateproof::checker::kMaxBoxes + 1;
  text.replace(at, 9, "boxes " + std::to_string(n));
  text.append(16 * n, 'x');  // enough bytes that the count is not "truncated"
  skateproof::checker::VerifyOptions o;
  o.threads = 1;
  const auto r = skateproof::checker::verify_certificate_text(text, o);
  CHECK(r.exit_code == 2);
  CHECK(r.reason.find("limit: 1048577 boxes") != std::string::npos);
}

TEST_CASE("a certificate file over 64 MiB is refused unread", "[fuzz]") {
  const std::string path = write("big.cert", "");
  std::filesystem::resize_file(path, skateproof::checker::kMaxCertificateBytes + 1);  // sparse
  const auto r = skateproof::checker::verify_certificate_file(path, {});
  CHECK(r.exit_code == 2);
  CHECK(r.reason.find("too large") != std::string::npos);
}

TEST_CASE("a TOML file over 1 MiB is an InputError", "[fuzz]") {
  std::string text = slurp(SKATEPROOF_SOURCE_DIR "/data/params/paper-section5.toml");
  text.append(std::size_t{1} << 20, '#');
  const std::string path = write("big.toml", text);
  CHECK_THROWS_WITH(skateproof::model::load_params(path), Catch::Contains("file too large"));
}

TEST_CASE("a state file over 64 KiB is an InputError", "[fuzz]") {
  const std::string text(skateproof::sim::kMaxStateBytes + 1, ' ');
  CHECK_THROWS_AS(skateproof::sim::parse_control_query("state.json", text), skateproof::InputError);
}

TEST_CASE("a campaign of more than 10^8 runs is an InputError", "[fuzz]") {
  std::string text = slurp(SKATEPROOF_SOURCE_DIR "/data/campaigns/paper-section5.toml");
  const std::size_t at = text.find("\nruns = ");
  REQUIRE(at != std::string::npos);
  text.replace(at + 1, text.find('\n', at + 1) - at - 1, "runs = 100000001");
  const std::string path = write("big-campaign.toml", text);
  CHECK_THROWS_WITH(skateproof::campaign::load_campaign(path),
                    Catch::Contains("runs: must be at most"));
}
