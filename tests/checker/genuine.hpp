#pragma once
// What `bounds PARAMS --reference BOUNDS --certificate FILE` writes, through the library: the
// genuine certificate the constant-record tests (kappa_test.cpp, kappa22_test.cpp) re-verify
// and mutate.
#include <catch2/catch.hpp>

#include <string>
#include <utility>
#include <vector>

#include "scaffold.hpp"
#include "skateproof/appendix/bounds.hpp"
#include "skateproof/certify/certificate.hpp"
#include "skateproof/certify/certify.hpp"
#include "skateproof/checker/reader.hpp"
#include "skateproof/checker/verify.hpp"
#include "skateproof/model/params.hpp"

namespace skateproof::test {

struct Genuine {
  model::Params p;
  std::string params_text;
  std::vector<CaseCertificate> cases;
  std::vector<ConstantCertificate> ks;
  AppendixQuestion q;
  bounds::BoundsResult r;
  std::string text;
};

/// Certify `params`, compute the bounds for `reference` keeping the records' partitions, and
/// write the certificate text (case slack 1e-9, record slack 1e-3, as `bounds` does).
inline Genuine make_genuine(const std::string& params, const std::string& reference) {
  Genuine out;
  out.p = model::load_params(params);
  out.params_text = slurp(out.p.source);
  const bounds::BoundsInput in = bounds::load_bounds_input(reference);
  certify::CertifyOptions co;
  co.max_seconds = 1e9;
  const certify::CertifyResult cr = certify::certify(out.p, co);
  REQUIRE(cr.verdict == certify::Verdict::kCertified);
  bounds::Options bo;
  bo.keep_record_leaves = true;
  out.r = bounds::compute(out.p, cr, in, bo);
  out.cases = certify::certificate_cases(cr, 1e-9);
  const bounds::AppendixRecords rec = bounds::certificate_records(out.r, in, 1e-3);
  out.ks = rec.records;
  out.q = rec.question;
  out.text = certificate_text(out.p, out.params_text, out.cases, out.ks, out.q);
  return out;
}

/// Each kind of `kinds` has `records` records in `rep`, each proving its quantity ≤ upper: the
/// branch and bound's bound raised by the slack 1e-3, so above that bound by at most 1.1e-3
/// relative, and above the value attained at a verified point.
using KindSup = std::pair<checker::ConstantKind, const appendix::Supremum*>;
inline void check_kinds(const checker::VerifyReport& rep, const std::vector<KindSup>& kinds,
                        std::size_t records) {
  for (const auto& [kind, sup] : kinds) {
    INFO(checker::constant_kind_name(kind));
    CHECK(rep.of(kind).records == records);
    CHECK(rep.of(kind).upper >= sup->upper);
    CHECK(rep.of(kind).upper <= sup->upper * (1 + 1.1e-3));
    CHECK(rep.of(kind).upper >= sup->attained);
  }
}

}  // namespace skateproof::test
