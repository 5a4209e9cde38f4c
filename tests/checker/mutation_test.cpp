// Genuine certificates (from the certifier, written by write_certificate)
// are accepted; ≥ 1000 seeded random corruptions are all rejected, each with the reason
// its kind calls for.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstring>
#include <map>
#include <random>

#include "skateproof/certify/certificate.hpp"
#include "skateproof/certify/certify.hpp"
#include "skateproof/checker/verify.hpp"
#include "skateproof/model/params.hpp"
#include "scaffold.hpp"

namespace {

using namespace skateproof;

const std::string kData = std::string(SKATEPROOF_SOURCE_DIR) + "/tests/checker/data/";

// What `skateproof certify --certificate` writes (src/skateproof/cli/cmd_certify.cpp), via the
// library.
std::vector<CaseCertificate> certified_cases(const model::Params& p, double tolerance) {
  certify::CertifyOptions co;
  co.tolerance = tolerance;
  co.max_seconds = 60;
  const certify::CertifyResult r = certify::certify(p, co);
  REQUIRE(r.verdict == certify::Verdict::kCertified);
  std::vector<CaseCertificate> cc;
  for (const auto& c : r.cases) {
    CaseCertificate k{c.mu, c.eps_sign, c.sign, c.min_abs_lower, c.min_abs_upper, {}};
    for (const auto& l : c.leaves) k.boxes.push_back(CertBox{l.cell.level, l.cell.index, l.lower});
    cc.push_back(std::move(k));
  }
  return cc;
}

checker::VerifyReport verify(const std::string& text) {
  return checker::verify_certificate_text(text, checker::VerifyOptions{});
}

double min_bound(const CaseCertificate& c) {
  double m = c.boxes.front().bound;
  for (const auto& b : c.boxes) m = std::min(m, b.bound);
  return m;
}

std::vector<std::size_t> line_starts(const std::string& t) {
  std::vector<std::size_t> s = {0};
  for (std::size_t i = 0; i + 1 < t.size(); ++i)
    if (t[i] == '\n') s.push_back(i + 1);
  return s;
}

struct Mutant {
  std::string text;
  std::vector<std::string> reasons;  // any one of these in the checker's reason
  std::string kind;
};

class Mutator {
 public:
  // Bounds are altered only in the first `early` boxes of a case: the checker reports the
  // first failure in file order, so a late one costs a full re-check (seconds).
  Mutator(const model::Params& p, std::vector<CaseCertificate> cases, std::uint64_t seed,
          std::size_t early)
      : p_(p),
        text_file_(test::slurp(p.source)),
        cases_(std::move(cases)),
        rng_(seed),
        early_(early) {
    genuine_ = certificate_text(p_, text_file_, cases_);
  }
  const std::string& genuine() const { return genuine_; }

  Mutant make(int kind) {
    auto cs = cases_;
    const std::size_t ci = pick(cs.size());
    CaseCertificate& c = cs[ci];
    const bool bound_kind = kind == 6 || kind == 9;
    std::sort(c.boxes.begin(), c.boxes.end(), [](const CertBox& x, const CertBox& y) {
      auto key = [](const CertBox& q) {
        std::array<std::uint64_t, 3> k;
        for (int e = 0; e < 3; ++e) k[e] = std::uint64_t{q.index[e]} << (32 - q.level[e]);
        return k;
      };
      return key(x) < key(y);
    });
    const std::size_t bi = pick(bound_kind ? std::min(early_, c.boxes.size()) : c.boxes.size());
    CertBox& b = c.boxes[bi];
    const int d = static_cast<int>(pick(3));
    auto out = [&](std::vector<std::string> why, const char* k) {
      return Mutant{certificate_text(p_, text_file_, cs), std::move(why), k};
    };
    switch (kind) {
      case 0:
        c.boxes.erase(c.boxes.begin() + static_cast<long>(bi));
        return out({"gap"}, "drop");
      case 1:
        c.boxes.push_back(b);
        return out({"overlap"}, "duplicate");
      case 2: {  // shift by one cell, staying in the domain: lands on covered ground
        const std::uint32_t n = std::uint32_t{1} << b.level[d];
        if (n == 1) return make(1);
        b.index[d] = b.index[d] + 1 < n ? b.index[d] + 1 : b.index[d] - 1;
        return out({"overlap"}, "shift");
      }
      case 3:  // shrink to one half
        if (b.level[d] == 32) return make(0);
        b.level[d] += 1;
        b.index[d] = 2 * b.index[d] + static_cast<std::uint32_t>(pick(2));
        return out({"gap"}, "shrink");
      case 4:  // grow to the parent cell
        if (b.level[d] == 0) return make(2);
        b.level[d] -= 1;
        b.index[d] /= 2;
        return out({"overlap"}, "grow");
      case 5: {  // split wrongly: both halves the same, or quarters that leave a hole
        if (b.level[d] >= 31) return make(0);
        CertBox h = b;
        if (pick(2)) {
          b.level[d] = h.level[d] = std::uint8_t(b.level[d] + 1);
          b.index[d] = h.index[d] = 2 * b.index[d];
          c.boxes.push_back(h);
          return out({"overlap"}, "split (same half twice)");
        }
        b.level[d] = h.level[d] = std::uint8_t(b.level[d] + 2);
        b.index[d] = 4 * b.index[d];
        h.index[d] = b.index[d] + 1 + static_cast<std::uint32_t>(pick(3));
        c.boxes.push_back(h);
        return out({"gap"}, "split (quarters)");
      }
      case 6: {  // raise a bound above the value at the box centre; L kept consistent
        const checker::DetHg det({p_.transverse.eps1, p_.transverse.eps2, p_.transverse.eps3,
                                  p_.transverse.eps4, c.mu, c.eps_sign, p_.domain.eta_lo,
                                  p_.domain.eta_hi});
        const auto u = test::unit_of(b);
        const auto v = det.at_unit_point(
            {0.5 * (u.lo[0] + u.hi[0]), 0.5 * (u.lo[1] + u.hi[1]), 0.5 * (u.lo[2] + u.hi[2])});
        b.bound =
            c.det_sign * (c.det_sign > 0 ? v[1] : v[0]) * (1 + std::ldexp(1.0, -int(pick(40))));
        c.L = min_bound(c);
        return out({"is false", "not confirmed"}, "raise bound");
      }
      case 7:  // claim a larger L than the smallest bound
        c.L = std::nextafter(c.L, 1.0) * (pick(2) ? 1.0 : 1.5);
        return out({"L: claimed"}, "raise L");
      case 8:  // claim a smaller L (a true but misreported statement: L must be the minimum)
        c.L = c.L * 0.5;
        return out({"L: claimed"}, "lower L");
      case 9:  // the opposite sign of det (checked from the first box on)
        c.det_sign = -c.det_sign;
        return out({"is false", "not confirmed"}, "det_sign");
      case 10:
        if (pick(2))
          c.eps_sign = -c.eps_sign;
        else
          c.mu = 1 - c.mu;
        return out({"cases: expected"}, "case label");
      case 11:
        c.U = c.L * 0.5;
        return out({"U:"}, "U below L");
      case 12:
        return flip_param_bit();
      case 13:
        return truncate();
      case 14:
        return reorder();
      default:
        return drop_case();
    }
  }

 private:
  std::size_t pick(std::size_t n) {
    return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_);
  }

  Mutant drop_case() {
    auto cs = cases_;
    cs.erase(cs.begin() + static_cast<long>(pick(cs.size())));
    return {certificate_text(p_, text_file_, cs), {"cases"}, "drop case"};
  }

  Mutant flip_param_bit() {
    std::string t = genuine_;
    const char* keys[] = {"plant.m",         "plant.Jb",        "transverse.eps1",
                          "transverse.eps2", "transverse.eps3", "transverse.eps4",
                          "transverse.eps6", "domain.eta_bar",  "gate.min_margin"};
    const std::string key = std::string("\nparam ") + keys[pick(9)] + " ";
    const std::size_t a = t.find(key) + key.size();
    const std::size_t e = t.find_first_of(" \n", a);
    const double x = std::strtod(t.substr(a, e - a).c_str(), nullptr);
    std::uint64_t bits;
    std::memcpy(&bits, &x, 8);
    bits ^= std::uint64_t{1} << pick(64);
    double y;
    std::memcpy(&y, &bits, 8);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%a", y);
    t.replace(a, e - a, buf);
    return {t, {"values hash mismatch", "canonical finite"}, "parameter bit"};
  }

  Mutant truncate() {
    const std::size_t at = pick(genuine_.size());
    return {genuine_.substr(0, at),
            {"truncated", "not a skateproof certificate", "format"},
            "truncate"};
  }

  Mutant reorder() {
    std::string t = genuine_;
    const auto starts = line_starts(t);
    auto line = [&](std::size_t i) {
      const std::size_t e = i + 1 < starts.size() ? starts[i + 1] : t.size();
      return t.substr(starts[i], e - starts[i]);
    };
    // Two different lines; rebuild the text with them swapped.
    std::size_t i = pick(starts.size()), j = pick(starts.size());
    while (line(i) == line(j)) j = pick(starts.size());
    if (i > j) std::swap(i, j);
    std::string r;
    for (std::size_t k = 0; k < starts.size(); ++k) r += line(k == i ? j : (k == j ? i : k));
    return {r,
            {"order", "format", "coverage", "not a skateproof certificate", "cases", "L: claimed",
             "params", "domain"},
            "reorder"};
  }

  model::Params p_;
  std::string text_file_;
  std::vector<CaseCertificate> cases_;
  std::mt19937_64 rng_;
  std::size_t early_;
  std::string genuine_;
};

}  // namespace

TEST_CASE("mutation: genuine certificates are accepted, corruptions rejected",
          "[checker][mutation]") {
  // Genuine: the branch and bound on one case (many mutations) and on four cases
  // (fewer: each re-check costs more), and the test scaffolding.
  const model::Params one = model::load_params(kData + "one-case.toml");
  const model::Params four = model::load_params(kData + "small-domain.toml");
  struct Source {
    const model::Params* p;
    std::vector<CaseCertificate> cases;
    int mutations;
  };
  const Source sources[] = {{&one, certified_cases(one, 0.5), 900},
                            {&four, certified_cases(four, 0.5), 64},
                            {&one, test::scaffold_cases(one, 4, 0, 1e-9, 0.5), 160}};
  std::map<std::string, int> seen;
  int total = 0;
  for (std::size_t s = 0; s < std::size(sources); ++s) {
    Mutator m(*sources[s].p, sources[s].cases, 1000 + s, 200);
    const auto ok = verify(m.genuine());
    INFO("genuine source " << s << ": " << ok.reason);
    REQUIRE(ok.exit_code == 0);
    for (int i = 0; i < sources[s].mutations; ++i) {
      const Mutant mu = m.make(i % 16);
      const auto rep = verify(mu.text);
      INFO("source " << s << ", mutation " << i << " (" << mu.kind << "): " << rep.reason);
      REQUIRE(rep.exit_code != 0);
      REQUIRE_FALSE(rep.reason.empty());
      bool expected = false;
      for (const auto& w : mu.reasons)
        expected = expected || rep.reason.find(w) != std::string::npos;
      CHECK(expected);
      ++seen[mu.kind];
      ++total;
    }
  }
  CHECK(total >= 1000);
  CHECK(seen.size() >= 15);
}
