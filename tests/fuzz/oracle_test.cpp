// The oracle and the mutator's model: the shipped certificate round-trips and passes; false
// claims of each kind (det bounds, tiling, cases, constant records) are caught.
#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <random>

#include "cert_model.hpp"
#include "oracle.hpp"
#include "skateproof/checker/verify.hpp"

namespace {

using skateproof::fuzz::CertModel;

std::string shipped() {
  std::ifstream in(SKATEPROOF_SOURCE_DIR "/proofs/certificates/paper-section5.cert",
                   std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Case 0 alone (μ = 0, no sign switch): a valid certificate a quarter of the size.
CertModel one_case() {
  CertModel c = *skateproof::fuzz::parse_model(shipped());
  c.cases.resize(1);
  c.mu = {0};
  c.sign_switch = false;
  // Case 0's record of each of the ten kinds.
  std::vector<skateproof::fuzz::CertConstant> keep;
  for (const auto& k : c.constants)
    if (k.case_index == 0) keep.push_back(k);
  c.constants = keep;
  return c;
}

}  // namespace

TEST_CASE("the model reads and re-spells the shipped certificate byte for byte", "[fuzz]") {
  const std::string text = shipped();
  const auto c = skateproof::fuzz::parse_model(text);
  REQUIRE(c);
  CHECK(skateproof::fuzz::serialise(*c, false) == text);
  CHECK(skateproof::fuzz::serialise(*c, true) == text);
}

TEST_CASE("the shipped certificate and its one-case reduction pass the oracle", "[fuzz][slow]") {
  CHECK_FALSE(skateproof::fuzz::oracle_failure(*skateproof::fuzz::parse_model(shipped())));
  const CertModel c = one_case();
  const std::string text = skateproof::fuzz::serialise(c, true);
  skateproof::checker::VerifyOptions o;
  o.threads = 1;
  CHECK(skateproof::checker::verify_certificate_text(text, o).exit_code == 0);
  CHECK_FALSE(skateproof::fuzz::oracle_failure(*skateproof::fuzz::parse_model(text)));
}

TEST_CASE("the oracle refutes a false bound, a gap, an overlap and a missing case", "[fuzz]") {
  const CertModel good = one_case();
  auto failure = [](CertModel c) {
    return skateproof::fuzz::oracle_failure(
        *skateproof::fuzz::parse_model(skateproof::fuzz::serialise(std::move(c), true)));
  };
  {
    CertModel c = good;
    c.cases[0].boxes[7].bound *= 1.5;  // above det H̄_g at the box's points
    const auto e = failure(c);
    REQUIRE(e);
    CHECK(e->find("below the bound") != std::string::npos);
  }
  {
    CertModel c = good;
    c.cases[0].det_sign = -1;
    CHECK(failure(c));
  }
  {
    // Case 0's record of each 3-D kind alone (the genuine ten pass: above), halved: the
    // quantity exceeds it somewhere, found before the missing kinds are.
    REQUIRE(good.constants.size() == 10);
    const char* kinds[] = {"inv_hg", "f_g", "x4_star", "dfg_deta", "f12",
                           "sigma1", "q0",  "beta1",   "beta0"};
    for (std::size_t n = 0; n < 9; ++n) {
      const auto& record = good.constants[1 + n];
      REQUIRE(record.kind == kinds[n]);
      REQUIRE(record.case_index == 0);
      CertModel c = good;
      c.constants = {record};
      for (auto& b : c.constants[0].boxes) b.bound *= 0.5;
      const auto e = failure(c);
      REQUIRE(e);
      CHECK(e->find(std::string(kinds[n]) + " = ") != std::string::npos);
      c.constants = {record};  // genuine, alone: true, but not every kind of the case
      const auto missing = failure(c);
      REQUIRE(missing);
      CHECK(missing->find("accepted with 0 kappa24 records for case 0") != std::string::npos);
    }
  }
  {
    CertModel c = good;
    c.cases[0].boxes.pop_back();
    const auto e = failure(c);
    REQUIRE(e);
    CHECK(e->find("measure") != std::string::npos);
  }
  {
    CertModel c = good;  // same measure, one cell moved onto its neighbour
    auto& b = c.cases[0].boxes;
    b.push_back(b[0]);
    b.erase(b.begin() + 1);
    CHECK(failure(c));
  }
  {
    CertModel c = good;
    c.sign_switch = true;  // now (μ, −1) is asked for too
    const auto e = failure(c);
    REQUIRE(e);
    CHECK(e->find("cases") != std::string::npos);
  }
}

TEST_CASE("mutations keep the certificate readable by the model", "[fuzz]") {
  std::mt19937_64 rng(17);
  CertModel c = one_case();
  for (int i = 0; i < 200; ++i) {
    skateproof::fuzz::mutate(c, rng);
    const auto back = skateproof::fuzz::parse_model(skateproof::fuzz::serialise(c, true));
    REQUIRE(back);
    c = *back;
  }
}
