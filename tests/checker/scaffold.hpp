#pragma once
// TEST SCAFFOLDING, not a certifier: builds genuine certificates for the checker's tests
// until (and besides) `skateproof certify --certificate`. An adaptive dyadic
// refinement whose box bounds are the checker's own Arb lower bounds shrunk by a margin;
// the certificates are written by the real writer (write_certificate), so the format path
// under test is the production one. Not independent of the checker: the mutation tests
// only use it as a source of valid certificates to corrupt.
#include <algorithm>
#include <cmath>
#include <deque>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "skateproof/certify/certificate.hpp"
#include "skateproof/checker/det_hg.hpp"
#include "skateproof/model/params.hpp"

namespace skateproof::test {

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline checker::UnitBox unit_of(const CertBox& b) {
  checker::UnitBox u;
  for (int d = 0; d < 3; ++d) {
    const double w = std::ldexp(1.0, -b.level[d]);
    u.lo[d] = b.index[d] * w;
    u.hi[d] = (b.index[d] + 1.0) * w;
  }
  return u;
}

/// One case: start from a uniform grid (levels la, la, le), split a cell along its widest
/// mean-value term until its lower bound reaches `fraction` of the smallest det sampled on
/// a 65×65×9 grid; bound = lower · (1 − margin).
inline CaseCertificate scaffold_case(const model::Params& p, int mu, int eps_sign, int la, int le,
                                     double margin, double fraction) {
  const auto& t = p.transverse;
  checker::DetHg det(
      {t.eps1, t.eps2, t.eps3, t.eps4, mu, eps_sign, p.domain.eta_lo, p.domain.eta_hi});
  CaseCertificate c{mu, eps_sign, 1, 0, std::numeric_limits<double>::infinity(), {}};
  double sampled = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 64; ++i)
    for (int j = 0; j <= 64; ++j)
      for (int k = 0; k <= 8; ++k)
        sampled = std::min(sampled, det.at_unit_point({i / 64.0, j / 64.0, k / 8.0})[1]);
  const double target = fraction * sampled;
  std::deque<CertBox> todo;
  for (std::uint32_t i = 0; i < (1u << la); ++i)
    for (std::uint32_t j = 0; j < (1u << la); ++j)
      for (std::uint32_t k = 0; k < (1u << le); ++k)
        todo.push_back({{std::uint8_t(la), std::uint8_t(la), std::uint8_t(le)}, {i, j, k}, 0});
  double L = std::numeric_limits<double>::infinity();
  while (!todo.empty()) {
    CertBox b = todo.front();
    todo.pop_front();
    const auto bb = det.lower_bound(unit_of(b), 1, target);
    if (bb.lower >= target) {
      b.bound = bb.lower * (1 - margin);
      L = std::min(L, b.bound);
      const auto u = unit_of(b);
      const auto v = det.at_unit_point(
          {0.5 * (u.lo[0] + u.hi[0]), 0.5 * (u.lo[1] + u.hi[1]), 0.5 * (u.lo[2] + u.hi[2])});
      c.U = std::min(c.U, v[1]);
      c.boxes.push_back(b);
      continue;
    }
    const int d = bb.widest;
    CertBox lo = b, hi = b;
    lo.level[d] = hi.level[d] = std::uint8_t(b.level[d] + 1);
    lo.index[d] = 2 * b.index[d];
    hi.index[d] = 2 * b.index[d] + 1;
    todo.push_back(lo);
    todo.push_back(hi);
  }
  c.L = L;
  return c;
}

/// All cases the parameter set calls for, in the format's order.
inline std::vector<CaseCertificate> scaffold_cases(const model::Params& p, int la, int le,
                                                   double margin, double fraction) {
  std::vector<CaseCertificate> cases;
  for (int mu : p.transverse.mu) {
    cases.push_back(scaffold_case(p, mu, 1, la, le, margin, fraction));
    if (p.transverse.sign_switch)
      cases.push_back(scaffold_case(p, mu, -1, la, le, margin, fraction));
  }
  return cases;
}

}  // namespace skateproof::test
