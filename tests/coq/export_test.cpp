// The Coq generator (src/skateproof/coq/export.hpp): exact numbers, the cases, the coverage tree.
// Whether the proofs check is decided by coqc (proofs/CMakeLists.txt, label coq).
#include <catch2/catch.hpp>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "skateproof/certify/certificate.hpp"
#include "skateproof/coq/export.hpp"
#include "skateproof/io/error.hpp"
#include "skateproof/model/params.hpp"

namespace {
const std::string kParams = std::string(SKATEPROOF_SOURCE_DIR) + "/data/params/paper-section5.toml";

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

std::size_t count(const std::string& s, const std::string& w) {
  std::size_t n = 0;
  for (auto i = s.find(w); i != std::string::npos; i = s.find(w, i + w.size())) ++n;
  return n;
}
}  // namespace

TEST_CASE("coq_round_down keeps 3 digits and never rounds up", "[coq]") {
  const auto b = skateproof::coq_round_down(0.0032909590280785737, 3);
  CHECK(b.mantissa == 329);
  CHECK(b.exp10 == 5);
  CHECK(skateproof::coq_round_down(0.995 * 0.011816, 3).mantissa == 117);
  for (double x : {1e-7, 0.00327, 0.1, 0.999999, 1.0, 123.456}) {
    const auto r = skateproof::coq_round_down(x, 3);
    CHECK(r.value() <= x);
    CHECK(r.value() > x * (1 - 1e-2));
  }
  CHECK_THROWS(skateproof::coq_round_down(0.0, 3));
}

TEST_CASE("sampled cases of the paper's set", "[coq]") {
  const auto p = skateproof::model::load_params(kParams);
  const auto cases = skateproof::coq_cases_sampled(p, 2, 0.995);
  REQUIRE(cases.size() == 4);  // μ ∈ {0, 1} × both signs
  for (const auto& c : cases) {
    CHECK(c.det_sign == 1);
    // sampled minima 0.011816 (μ = 0) and 0.003291 (μ = 1), L just below them
    const double min = c.mu == 0 ? 0.011816 : 0.003291;
    CHECK(c.L.value() < min);
    CHECK(c.L.value() > 0.98 * min);
  }
}

TEST_CASE("the development states the file's doubles exactly and covers the square", "[coq]") {
  const auto p = skateproof::model::load_params(kParams);
  const std::string text = read(kParams);
  const auto cases = skateproof::coq_cases_sampled(p, 2, 0.995);
  const auto f = skateproof::coq_development(p, text, "paper-section5", cases);
  const std::string& params = f.at("Params.v");
  // 0.15 = 5404319552844595 / 2^55 and 0.8 = 3602879701896397 / 2^52, exactly
  CHECK(std::ldexp(5404319552844595.0, -55) == 0.15);
  CHECK(std::ldexp(3602879701896397.0, -52) == 0.8);
  CHECK(count(params, "Definition eps1 := (5404319552844595 / 36028797018963968).") == 1);
  CHECK(count(params, "Definition eps3 := (3602879701896397 / 4503599627370496).") == 1);
  CHECK(count(params, "Definition eta_lo := (- 1).") == 1);
  CHECK(count(params, "params_file_fnv1a64 ") == 1);
  for (const char* name : {"Case_mu0_pos.v", "Case_mu1_pos.v"}) {
    const std::string& v = f.at(name);
    CHECK(count(v, "Proof. piece. Qed.") == 2 * 16);  // 4 × 4 pieces at each end of η̄
    CHECK(count(v, "exact (split_") == 2 * 15);       // a binary tree over 16 leaves
    CHECK(count(v, "Theorem det_Hg_bar_") == 1);
  }
  // η̄ ∈ [−1, 1]: each negated case is its μ's case mirrored, the lo end from the hi end.
  for (const char* mu : {"mu0", "mu1"}) {
    const std::string& v = f.at(std::string("Case_") + mu + "_neg.v");
    const std::string from = std::string("Case_") + mu + "_pos";
    CHECK(count(v, "Proof. piece. Qed.") == 0);
    CHECK(count(v, "Require Skateproof." + from + ".") == 1);
    CHECK(count(v, "exact (" + from + ".hi_all b y Hb Hy).") == 1);
    CHECK(count(v, "exact (" + from + ".lo_all b y Hb Hy).") == 1);
    CHECK(count(v, "Theorem det_Hg_bar_") == 1);
    const std::string& pos = f.at(from + ".v");
    CHECK(v.substr(v.find("Definition L := "), 40) == pos.substr(pos.find("Definition L := "), 40));
  }
  for (const auto& [name, v] : f) {
    CHECK(count(v, "Admitted") == 0);
    CHECK(count(v, "Axiom") == 0);
  }
  CHECK(count(f.at("Case_mu1_neg.v"), "Definition E1 := (- eps1).") == 1);
}

TEST_CASE("every theorem is stated for the file's decimals too, exactly as written", "[coq]") {
  const auto p = skateproof::model::load_params(kParams);
  const std::string text = read(kParams);
  const auto f = skateproof::coq_development(p, text, "paper-section5",
                                             skateproof::coq_cases_sampled(p, 2, 0.995));
  // The paper's values: 0.15 = 15/100 (not 5404319552844595 / 2^55), 2.0 = 20/10, -1.0.
  const std::string& dec = f.at("ParamsDecimal.v");
  CHECK(count(dec, "Definition eps1 := (15 / 100).") == 1);
  CHECK(count(dec, "Definition eps2 := (20 / 10).") == 1);
  CHECK(count(dec, "Definition eps3 := (8 / 10).") == 1);
  CHECK(count(dec, "Definition eps4 := (64 / 100).") == 1);
  CHECK(count(dec, "Definition eta_lo := (- (10 / 10)).") == 1);
  CHECK(count(dec, "Definition eta_hi := (10 / 10).") == 1);
  for (const char* c : {"mu0_pos", "mu0_neg", "mu1_pos", "mu1_neg"}) {
    const std::string bin = f.at(std::string("Case_") + c + ".v");
    const std::string d = f.at(std::string("Case_") + c + "_decimal.v");
    CHECK(count(d, "Require Import Skateproof.Skateproof Skateproof.ParamsDecimal.") == 1);
    CHECK(count(d, std::string("Theorem det_Hg_bar_") + c + "_decimal :") == 1);
    CHECK(count(bin, "Require Import Skateproof.Skateproof Skateproof.Params.") == 1);
    // The same L and the same pieces for both readings.
    CHECK(count(d, "Proof. piece. Qed.") == count(bin, "Proof. piece. Qed."));
    CHECK(bin.substr(bin.find("Definition L := "), 40) == d.substr(d.find("Definition L := "), 40));
    CHECK(count(f.at("All.v"), std::string(", det_Hg_bar_") + c + "_decimal") == 1);
    CHECK(count(f.at("_CoqProject"), std::string("Case_") + c + "_decimal.v\n") == 1);
  }
  CHECK(count(f.at("All.v"), "Print Assumptions all_theorems.") == 1);
  CHECK(count(f.at("All.v"), "Print Assumptions") == 1);
  CHECK(count(f.at("HxiDecimal.v"), "Theorem det_H_xi_value_decimal") == 1);
  CHECK(count(f.at("_CoqProject"), "ParamsDecimal.v\nHxi.v\nHxiDecimal.v\n") == 1);
}

TEST_CASE("without lo = -hi in a reading, the negated cases get their own pieces", "[coq]") {
  const std::string text = read(kParams);
  const auto with_eta = [&](const std::string& eta) {
    const std::string from = "eta_bar = [-1.0, 1.0]";
    REQUIRE(text.find(from) != std::string::npos);
    std::string t = text;
    t.replace(t.find(from), from.size(), "eta_bar = " + eta);
    const std::string path = "coq-export-eta-" + std::to_string(::getpid()) + ".toml";
    std::ofstream(path) << t;
    const auto p = skateproof::model::load_params(path);
    std::filesystem::remove(path);
    return skateproof::coq_development(p, t, "x", skateproof::coq_cases_sampled(p, 2, 0.995));
  };
  // Asymmetric: both readings prove each case piece by piece.
  const auto a = with_eta("[-1.0, 0.5]");
  for (const char* c : {"Case_mu0_neg.v", "Case_mu0_neg_decimal.v", "Case_mu1_neg_decimal.v"})
    CHECK(count(a.at(c), "Proof. piece. Qed.") == 2 * 16);
  // The same doubles, spelled -1.0 and 1: the doubles mirror; the decimals (- (10 / 10)) and
  // (1) are not spelled as negatives of each other, so they take the pieces (never wrong).
  const auto b = with_eta("[-1.0, 1]");
  CHECK(count(b.at("Case_mu0_neg.v"), "Proof. piece. Qed.") == 0);
  CHECK(count(b.at("Case_mu0_neg_decimal.v"), "Proof. piece. Qed.") == 2 * 16);
}

TEST_CASE("decimal literals: TOML's spellings, each the exact rational it denotes", "[coq]") {
  const std::string text = read(kParams);
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    const auto at = t.find(from);
    REQUIRE(at != std::string::npos);
    t.replace(at, from.size(), to);
    return t;
  };
  const auto decimals = [&](const std::string& t) {
    const std::string path = (std::filesystem::temp_directory_path() /
                              ("skateproof-coq-literal-" + std::to_string(::getpid()) + ".toml"))
                                 .string();
    std::ofstream(path, std::ios::binary) << t;
    const auto p = skateproof::model::load_params(path);
    std::filesystem::remove(path);
    return skateproof::coq_development(p, t, "lit", skateproof::coq_cases_sampled(p, 1, 0.99))
        .at("ParamsDecimal.v");
  };
  // Underscores, exponents, an explicit sign, an integer, and an array element.
  CHECK(count(decimals(with("eps1 = 0.15", "eps1 = 1_5.0e-2")), "eps1 := (150 / 1000).") == 1);
  CHECK(count(decimals(with("eps3 = 0.8", "eps3 = +8E-1")), "eps3 := (8 / 10).") == 1);
  CHECK(count(decimals(with("eps2 = 2.0", "eps2 = 2")), "eps2 := (2).") == 1);
  // 0.000064e4 = 64 / 10^6 · 10^4; leading zeros go, the digits written stay.
  CHECK(count(decimals(with("eps4 = 0.64", "eps4 = 0.000_064e4")), "eps4 := (64 / 100).") == 1);
  CHECK(count(decimals(with("eta_bar = [-1.0, 1.0]", "eta_bar = [-0.89, 0.5]")),
              "eta_lo := (- (89 / 100)).") == 1);
  // A text that is not the one the values were loaded from is refused, not stated.
  const auto p = skateproof::model::load_params(kParams);
  CHECK_THROWS_WITH(skateproof::coq_development(p, with("eps1 = 0.15", "eps1 = 0.16"), "x",
                                                skateproof::coq_cases_sampled(p, 1, 0.99)),
                    Catch::Contains("transverse.eps1: literal 0.16 does not read as the loaded"));
}

TEST_CASE("the committed development of the paper's set is the generator's output", "[coq]") {
  const auto p = skateproof::model::load_params(kParams);
  const auto f = skateproof::coq_development(p, read(kParams), "paper-section5",
                                             skateproof::coq_cases_sampled(p, 2, 0.995));
  for (const auto& [name, v] : f)
    CHECK(read(std::string(SKATEPROOF_SOURCE_DIR) + "/proofs/coq/paper-section5/" + name) == v);
}

TEST_CASE("a certificate is taken only for the parameter values it was made for", "[coq]") {
  const auto p = skateproof::model::load_params(kParams);
  const std::string cert =
      std::string(SKATEPROOF_SOURCE_DIR) + "/proofs/certificates/paper-section5.cert";
  // The genuine certificate gives the set's four cases (mu, sign of (eps1, eps3)).
  const auto cases = skateproof::coq_cases_from_certificate(p, read(kParams), cert, 8, 0.995);
  CHECK(cases.size() == 4);
  // The same certificate for other values of eps4 is refused, whatever the file's hash.
  auto other = p;
  other.transverse.eps4 = 0.03;
  CHECK_THROWS_WITH(skateproof::coq_cases_from_certificate(other, read(kParams), cert, 8, 0.995),
                    Catch::Contains("param eps4: made for other parameter values"));
  auto other_eta = p;
  other_eta.domain.eta_hi = 0.5;
  CHECK_THROWS_WITH(
      skateproof::coq_cases_from_certificate(other_eta, read(kParams), cert, 8, 0.995),
      Catch::Contains("made for another eta_bar range"));
  // Not a certificate at all.
  const std::string junk = "coq_export_test_cert.txt";
  {
    std::ofstream out(junk);
    out << "skateproof-certificate 1\nparams_file_fnv1a64 0000000000000000\n";
  }
  CHECK_THROWS_AS(skateproof::coq_cases_from_certificate(p, read(kParams), junk, 2, 0.995),
                  skateproof::InputError);
}

TEST_CASE("a certificate's cases must be exactly the parameter file's", "[coq]") {
  // Only the reader's syntax matters to export-coq (Coq re-proves every claim), so one box per
  // case will do; what must match is the list of cases: the file's mu in order, each with
  // eps_sign +1 then -1 (sign_switch), none missing, extra, repeated or reordered.
  const auto p = skateproof::model::load_params(kParams);
  const std::string text = read(kParams);
  const auto one = [](int mu, int eps_sign) {
    return skateproof::CaseCertificate{mu,    eps_sign, 1,
                                       0.001, 0.002,    {{{0, 0, 0}, {0, 0, 0}, 0.001}}};
  };
  const std::string path = "coq_export_test_cases.cert";
  const auto from = [&](const skateproof::model::Params& made_for,
                        const std::vector<skateproof::CaseCertificate>& cases) {
    std::ofstream(path) << skateproof::certificate_text(made_for, text, cases);
    return skateproof::coq_cases_from_certificate(p, text, path, 2, 0.995);
  };
  const auto refusal = [&](const skateproof::model::Params& made_for,
                           const std::vector<skateproof::CaseCertificate>& cases) {
    try {
      from(made_for, cases);
    } catch (const skateproof::InputError& e) {
      const std::string m = e.what();
      CHECK(m.find('\n') == std::string::npos);  // one line
      return m;
    }
    return std::string("accepted");
  };
  CHECK(from(p, {one(0, 1), one(0, -1), one(1, 1), one(1, -1)}).size() == 4);
  CHECK(refusal(p, {one(0, 1), one(0, -1), one(1, 1)}) ==
        path + ": cases: the certificate has 3 cases, " + kParams +
            " asks for 4 (a certificate for another parameter file)");
  CHECK(refusal(p, {one(0, 1), one(0, -1), one(1, 1), one(1, -1), one(1, -1)}) ==
        path + ": cases: the certificate has 5 cases, " + kParams +
            " asks for 4 (a certificate for another parameter file)");
  CHECK_THAT(refusal(p, {one(0, 1), one(0, 1), one(1, 1), one(1, -1)}),
             Catch::Matches(".*: case 1: line [0-9]+ is mu 0 eps_sign 1, but case 1 of .* is mu 0 "
                            "eps_sign -1 \\(a certificate for another parameter file\\)"));
  CHECK_THAT(refusal(p, {one(1, 1), one(1, -1), one(0, 1), one(0, -1)}),
             Catch::Contains(": case 0: line 22 is mu 1 eps_sign 1, but case 0 of"));
  // Made for mu = [0] only (two cases): another question, whatever its cases say.
  auto mu0 = p;
  mu0.transverse.mu = {0};
  CHECK(refusal(mu0, {one(0, 1), one(0, -1)}) ==
        path + ": param transverse.mu: the certificate is about mu = [0], " + kParams +
            " has mu = [0, 1] (a certificate for another parameter file)");
  auto no_switch = p;
  no_switch.transverse.sign_switch = false;
  CHECK(refusal(no_switch, {one(0, 1), one(1, 1)}) ==
        path + ": param transverse.sign_switch: the certificate has sign_switch false, " + kParams +
            " has true (a certificate for another parameter file)");
  auto other_eps6 = p;
  other_eps6.transverse.eps6 = 0.5;
  CHECK_THAT(refusal(other_eps6, {one(0, 1), one(0, -1), one(1, 1), one(1, -1)}),
             Catch::Contains("param eps6: made for other parameter values"));
}
