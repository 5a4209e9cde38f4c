// A certificate is about parameter values, not about a file hash: with --params (and in the
// gate) the certificate's values must equal the file's bit for bit, and its cases and η̄
// domain must be exactly those the file's values call for. Each forgery below was accepted
// when only the recorded file hash was compared; each must now be rejected with its reason.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "skateproof/certify/certificate.hpp"
#include "skateproof/certify/certify.hpp"
#include "skateproof/checker/reader.hpp"
#include "skateproof/checker/verify.hpp"
#include "skateproof/gate/gate.hpp"
#include "skateproof/model/params.hpp"
#include "scaffold.hpp"

namespace {

using namespace skateproof;
namespace fs = std::filesystem;

const std::string kRoot = SKATEPROOF_SOURCE_DIR;
const std::string kParams = kRoot + "/data/params/paper-section5.toml";
const std::string kCert = kRoot + "/proofs/certificates/paper-section5.cert";

std::string hex16(std::uint64_t h) {
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

// A box of a certificate as read, as the writer takes it.
CertBox cert_box(const checker::Cell& cell) {
  return CertBox{
      {std::uint8_t(cell.level[0]), std::uint8_t(cell.level[1]), std::uint8_t(cell.level[2])},
      {std::uint32_t(cell.index[0]), std::uint32_t(cell.index[1]), std::uint32_t(cell.index[2])},
      cell.bound};
}

// The shipped certificate's cases, as the writer takes them.
std::vector<CaseCertificate> shipped_cases() {
  const checker::Certificate c = checker::parse_certificate(test::slurp(kCert));
  std::vector<CaseCertificate> out;
  for (const auto& r : c.cases) {
    CaseCertificate k{r.mu, r.eps_sign, r.det_sign, r.L, r.U, {}};
    for (const auto& cell : r.cells) k.boxes.push_back(cert_box(cell));
    out.push_back(std::move(k));
  }
  return out;
}

// The shipped certificate's Appendix constants, as the writer takes them.
// The shipped certificate's question (the reader's Question as the writer's AppendixQuestion).
AppendixQuestion shipped_question() {
  const checker::Question q = checker::parse_certificate(test::slurp(kCert)).question;
  AppendixQuestion a;
  a.step1 = q.step1;
  a.eta_lo = q.eta_lo;
  a.eta_hi = q.eta_hi;
  a.u_r_max = q.u_r_max;
  a.u_r3_max = q.u_r3_max;
  a.eta_bar_dot_max = q.eta_bar_dot_max;
  a.K_g = q.K;
  a.W_g = q.W;
  a.eps_g = q.eps_g;
  return a;
}

std::vector<ConstantCertificate> shipped_constants() {
  const checker::Certificate c = checker::parse_certificate(test::slurp(kCert));
  std::vector<ConstantCertificate> out;
  for (const auto& r : c.constants) {
    ConstantCertificate k;
    // The two enums list the kinds in the file's order; the writer spells each kind by its
    // own table, so a mismatch here would fail the byte-for-byte comparison below.
    k.kind = static_cast<ConstantCertificate::Kind>(static_cast<int>(r.kind));
    k.case_index = r.case_index;
    k.eta_lo = r.eta_lo;
    k.eta_hi = r.eta_hi;
    k.W = r.W;
    for (const auto& cell : r.cells) k.boxes.push_back(cert_box(cell));
    out.push_back(std::move(k));
  }
  return out;
}

// `text` with its params_file_fnv1a64 rewritten to the hash of `file_text`: the forger's step.
std::string forge_file_hash(std::string text, const std::string& file_text) {
  const std::string key = "\nparams_file_fnv1a64 ";
  const std::size_t a = text.find(key) + key.size();
  text.replace(a, 16, hex16(checker::fnv1a64(file_text)));
  return text;
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const std::size_t a = s.find(from);
  REQUIRE(a != std::string::npos);
  s.replace(a, from.size(), to);
  return s;
}

struct Work {
  fs::path dir;
  Work() : dir(fs::temp_directory_path() / ("skateproof-binding-" + std::to_string(::getpid()))) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Work() { fs::remove_all(dir); }
  // Writes <stem>.toml and, when cert is not empty, <stem>.cert; returns the .toml path.
  std::string set(const std::string& stem, const std::string& params, const std::string& cert) {
    const std::string p = (dir / (stem + ".toml")).string();
    std::ofstream(p, std::ios::binary) << params;
    if (!cert.empty()) std::ofstream(dir / (stem + ".cert"), std::ios::binary) << cert;
    return p;
  }
};

checker::VerifyReport verify(const std::string& cert, const std::string& params_file) {
  checker::VerifyOptions o;
  o.params_file = params_file;
  return checker::verify_certificate_text(cert, o);
}

void rejected(const checker::VerifyReport& r, const std::string& why) {
  INFO(r.reason);
  CHECK(r.exit_code == 1);
  CHECK(r.reason.find(why) != std::string::npos);
}

// The gate must fail the set: by the binding (why), or, for a set that is not transverse,
// by that finding itself when the gate reaches it before looking at the certificate.
void gate_fails(const Work& w, const std::string& file, const std::string& why) {
  const gate::Outcome g = gate::check_one(file, w.dir.string(), false);
  INFO(g.message);
  CHECK(g.code == 1);
  CHECK(g.message.find(": FAIL: ") != std::string::npos);
  CHECK((g.message.find(why) != std::string::npos ||
         g.message.find("transversality violated") != std::string::npos));
}

}  // namespace

TEST_CASE("binding: the shipped certificate against its own file", "[checker][binding]") {
  const std::string cert = test::slurp(kCert), params = test::slurp(kParams);
  const auto ok = verify(cert, kParams);
  INFO(ok.reason);
  REQUIRE(ok.exit_code == 0);
  CHECK(ok.note.empty());
  CHECK(ok.min_margin == 0);

  Work w;
  // A comment changes the hash, not the values: still valid, with a staleness note.
  const auto edited = verify(cert, w.set("commented", params + "# a comment\n", ""));
  INFO(edited.reason);
  CHECK(edited.exit_code == 0);
  CHECK(edited.note.find("stale file hash") != std::string::npos);

  // An unreadable or malformed parameter file is bad input, one line FILE: KEY: problem.
  const auto missing = verify(cert, (w.dir / "absent.toml").string());
  CHECK(missing.exit_code == 2);
  CHECK(missing.reason ==
        (w.dir / "absent.toml").string() + ": (file): cannot read file (not found)");
  const std::string bad = w.set("unknown", replaced(params, "eps4 =", "esp4 = 1\neps4 ="), "");
  const auto unknown = verify(cert, bad);
  CHECK(unknown.exit_code == 2);
  CHECK(unknown.reason == bad + ": transverse.esp4: unknown key");
}

TEST_CASE("binding: forged certificates are rejected with their reason", "[checker][binding]") {
  const std::string cert = test::slurp(kCert), params = test::slurp(kParams);
  const model::Params paper = model::load_params(kParams);
  const auto cases = shipped_cases();
  // The writer reproduces it, constant records included.
  REQUIRE(!shipped_constants().empty());
  REQUIRE(certificate_text(paper, params, cases, shipped_constants(), shipped_question()) == cert);
  Work w;

  SECTION("forged hash: the paper certificate for a set whose det H_g_bar changes sign") {
    const std::string other = replaced(params, "eps4 = 0.64", "eps4 = 0.03");
    const std::string forged = forge_file_hash(cert, other);
    const std::string f = w.set("eps4", other, forged);
    rejected(verify(forged, f), "params: transverse.eps4: the certificate is about");
    gate_fails(w, f, "transverse.eps4");
  }
  SECTION("swapped values: (eps1, eps3) exchanged in the file, hash forged") {
    std::string other = replaced(params, "eps1 = 0.15", "eps1 = 0.8");
    other = replaced(other, "eps3 = 0.8", "eps3 = 0.15");
    const std::string forged = forge_file_hash(cert, other);
    const std::string f = w.set("swapped", other, forged);
    rejected(verify(forged, f), "params: transverse.eps1");
    gate_fails(w, f, "transverse.eps1");
  }
  SECTION("swapped values: (eps2, eps4) exchanged in the certificate, genuine file hash") {
    model::Params q = paper;
    std::swap(q.transverse.eps2, q.transverse.eps4);
    const std::string forged = certificate_text(q, params, cases);
    rejected(verify(forged, kParams), "params: transverse.eps2");
    gate_fails(w, w.set("paper-section5", params, forged), "transverse.eps2");
  }
  SECTION("other-set certificate: another parameter set's values under the paper's hash") {
    const model::Params one = model::load_params(kRoot + "/tests/checker/data/one-case.toml");
    const std::string forged =
        certificate_text(one, params, test::scaffold_cases(one, 4, 0, 1e-9, 0.5));
    REQUIRE(verify(forged, "").exit_code == 0);  // a valid certificate, for its own values
    rejected(verify(forged, kParams), "(a certificate for other values)");
    gate_fails(w, w.set("paper-section5", params, forged), "a certificate for other values");
  }
  SECTION("the mu = 1 cases deleted") {
    model::Params q = paper;
    q.transverse.mu = {0};
    std::vector<CaseCertificate> kept;
    for (const auto& c : cases)
      if (c.mu == 0) kept.push_back(c);
    const std::string forged = certificate_text(q, params, kept);
    // True of mu = 0 alone (|det| >= 0.0117 there), so valid without the file ...
    const auto alone = verify(forged, "");
    INFO(alone.reason);
    REQUIRE(alone.exit_code == 0);
    CHECK(alone.L > 0.0117);
    // ... but the file asks for mu in {0, 1}, whose minimum is 0.00326.
    rejected(verify(forged, kParams), "params: transverse.mu: the certificate is about [0] but");
    gate_fails(w, w.set("paper-section5", params, forged), "transverse.mu");
  }
  SECTION("a certificate on eta_bar in [-0.5, 0.5] relabelled with the paper's hash") {
    model::Params q = paper;
    q.domain.eta_lo = -0.5;
    q.domain.eta_hi = 0.5;
    const std::string forged = certificate_text(q, params, cases);
    rejected(verify(forged, kParams), "params: domain.eta_bar (lo)");
    gate_fails(w, w.set("paper-section5", params, forged), "domain.eta_bar");
  }
  SECTION("min_margin relabelled") {
    const std::string margin = params + "\n[gate]\nmin_margin = 0.005\n";
    // The paper certificate (min_margin 0) under the margin file's hash.
    const std::string forged = forge_file_hash(cert, margin);
    const std::string f = w.set("margin", margin, forged);
    rejected(verify(forged, f), "params: gate.min_margin");
    gate_fails(w, f, "gate.min_margin");
    // An honest certificate of the margin file: valid, but its L is below the file's margin,
    // which the gate takes from the file.
    model::Params q = paper;
    q.min_margin = 0.005;
    const std::string honest = certificate_text(q, margin, cases);
    const auto rep = verify(honest, f);
    INFO(rep.reason);
    CHECK(rep.exit_code == 0);
    CHECK(rep.min_margin == 0.005);
    w.set("margin", margin, honest);
    gate_fails(w, f, "is below min_margin");
  }
}

TEST_CASE("binding: certify and check agree when eps5 eps6 < 0", "[checker][binding][gate]") {
  // Hypothesis 2 of Proposition 4.1 needs det H_xi = eps5 eps6 / 2 != 0: a negative value
  // satisfies it. certify's verdict and the gate must both say so.
  Work w;
  const std::string f =
      w.set("negative", replaced(test::slurp(kParams), "eps6 = 0.6", "eps6 = -0.6"), "");
  certify::CertifyOptions co;
  const auto r = certify::certify(model::load_params(f), co);
  CHECK(r.verdict == certify::Verdict::kCertified);
  CHECK(r.det_Hxi_upper < 0);
  const gate::Outcome g = gate::check_one(f, w.dir.string(), true);
  INFO(g.message);
  CHECK(g.code == 0);
}
