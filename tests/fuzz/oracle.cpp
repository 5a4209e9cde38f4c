#include "oracle.hpp"

#include <gmpxx.h>

#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <boost/multiprecision/mpfr.hpp>
#include <cmath>
#include <random>

namespace skateproof::fuzz {
namespace {

namespace mp = boost::multiprecision;
using Fast = mp::number<mp::mpfr_float_backend<80>>;     // ≈ 266 bits
using Exact = mp::number<mp::mpfr_float_backend<1200>>;  // ≈ 4000 bits: the confirmation

/// Parameters of one case, ε1 and ε3 carrying its sign (Sec. V's sgn(u_r1) switch).
struct CaseData {
  double e1, e2, e3, e4;
  int mu;
  double eta_lo, eta_hi;
};

/// u: unit coordinates (α_i = 2π u_i, η̄ = lo + (hi − lo) u_3), exact dyadic rationals given as
/// numerator / 2^level.
struct UnitPoint {
  std::array<mpq_class, 3> u;
};

template <class R>
R to_r(const mpq_class& q) {
  R r;
  mpfr_set_q(r.backend().data(), q.get_mpq_t(), MPFR_RNDN);
  return r;
}

/// det H̄_g(α, η̄) = Nc(α) / (1 + w²)^{3/2} (Coq det_Hg_bar_Nc), with
/// Nc = ε1ε2ε3ε4/4 + (ε1²ε2ε4/3) s1 s2 − (ε1²ε2²ε3/12) c1 s1 c2,
/// w = fc3 + η̄ fc1, fc1 = ε1 (s1 + μ) + ε3 (s2 + μ), fc3 = (ε1ε2/4) sin 2α1 − ε4 c2 (37).
template <class R>
R det_at(const CaseData& k, const UnitPoint& p) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const R two_pi = 2 * boost::math::constants::pi<R>();
  const R a1 = two_pi * to_r<R>(p.u[0]), a2 = two_pi * to_r<R>(p.u[1]);
  const R lo(k.eta_lo), hi(k.eta_hi);
  const R eta = lo + (hi - lo) * to_r<R>(p.u[2]);
  const R e1(k.e1), e2(k.e2), e3(k.e3), e4(k.e4), mu(k.mu);
  const R s1 = sin(a1), c1 = cos(a1), s2 = sin(a2), c2 = cos(a2);
  const R nc = e1 * e2 * e3 * e4 / 4 + e1 * e1 * e2 * e4 / 3 * s1 * s2 -
               e1 * e1 * e2 * e2 * e3 / 12 * c1 * s1 * c2;
  const R fc1 = e1 * (s1 + mu) + e3 * (s2 + mu);
  const R fc3 = e1 * e2 / 4 * sin(2 * a1) - e4 * c2;
  const R w = fc3 + eta * fc1;
  const R q = 1 + w * w;
  return nc / (q * sqrt(q));
}

std::string point_text(const UnitPoint& p) {
  return "(" + p.u[0].get_str() + ", " + p.u[1].get_str() + ", " + p.u[2].get_str() + ")";
}

std::string box_text(std::size_t ci, std::size_t bi, const CertBox& b) {
  std::string s = "case " + std::to_string(ci) + " box " + std::to_string(bi) + " (";
  for (int d = 0; d < 3; ++d) s += std::to_string(b.level[d]) + " ";
  for (int d = 0; d < 3; ++d) s += std::to_string(b.index[d]) + " ";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a)", b.bound);
  return s + buf;
}

struct RationalBox {
  std::array<mpq_class, 3> lo, hi;
};

RationalBox rational(const CertBox& b) {
  RationalBox r;
  for (int d = 0; d < 3; ++d) {
    mpz_class den = 1;
    den <<= b.level[d];
    const mpz_class k(static_cast<unsigned long>(b.index[d]));
    r.lo[d] = mpq_class(k, den);
    r.hi[d] = mpq_class(k + 1, den);
    r.lo[d].canonicalize();
    r.hi[d].canonicalize();
  }
  return r;
}

std::optional<std::string> tiling_failure(const CertCase& cs, std::size_t ci) {
  std::vector<RationalBox> boxes;
  boxes.reserve(cs.boxes.size());
  mpq_class measure = 0;
  for (std::size_t i = 0; i < cs.boxes.size(); ++i) {
    RationalBox r = rational(cs.boxes[i]);
    mpq_class v = 1;
    for (int d = 0; d < 3; ++d) {
      if (r.lo[d] < 0 || r.hi[d] > 1)
        return box_text(ci, i, cs.boxes[i]) + ": tiling: outside the domain";
      v *= r.hi[d] - r.lo[d];
    }
    measure += v;
    boxes.push_back(std::move(r));
  }
  if (measure != 1)
    return "case " + std::to_string(ci) + ": tiling: cells measure " + measure.get_str() +
           " of the domain, not 1";
  // Pairwise interior-disjoint, by a sweep in α1 (exact comparisons throughout).
  std::vector<std::size_t> order(boxes.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return boxes[a].lo[0] < boxes[b].lo[0]; });
  for (std::size_t a = 0; a < order.size(); ++a) {
    const RationalBox& A = boxes[order[a]];
    for (std::size_t b = a + 1; b < order.size() && boxes[order[b]].lo[0] < A.hi[0]; ++b) {
      const RationalBox& B = boxes[order[b]];
      if (A.lo[1] < B.hi[1] && B.lo[1] < A.hi[1] && A.lo[2] < B.hi[2] && B.lo[2] < A.hi[2])
        return box_text(ci, order[a], cs.boxes[order[a]]) + " and " +
               box_text(ci, order[b], cs.boxes[order[b]]) + ": tiling: interiors overlap";
    }
  }
  return std::nullopt;
}

// Points of a box: its 8 corners, its centre and three random points (seeded by the box, so a
// report is reproducible).
std::vector<UnitPoint> samples(const CertBox& b, std::size_t seed) {
  const RationalBox r = rational(b);
  std::vector<UnitPoint> pts;
  for (int c = 0; c < 8; ++c) {
    UnitPoint p;
    for (int d = 0; d < 3; ++d) p.u[d] = (c >> d) & 1 ? r.hi[d] : r.lo[d];
    pts.push_back(p);
  }
  UnitPoint mid;
  for (int d = 0; d < 3; ++d) mid.u[d] = (r.lo[d] + r.hi[d]) / 2;
  pts.push_back(mid);
  std::mt19937_64 rng(seed);
  for (int k = 0; k < 3; ++k) {
    UnitPoint p;
    for (int d = 0; d < 3; ++d) {
      const mpq_class t(mpz_class(static_cast<unsigned long>(rng() >> 11)), mpz_class(1)
                                                                                << 53);  // [0, 1)
      p.u[d] = r.lo[d] + (r.hi[d] - r.lo[d]) * t;
      p.u[d].canonicalize();
    }
    pts.push_back(p);
  }
  return pts;
}

}  // namespace

std::optional<std::string> oracle_failure(const CertModel& c) {
  if (fnv1a64(param_lines(c)) != c.values_hash)
    return "params: accepted, but the values hash does not match the param lines";
  if (c.domain_lo != c.eta_lo || c.domain_hi != c.eta_hi || !(c.eta_lo <= c.eta_hi))
    return "params: accepted, but the domain line differs from domain.eta_bar or is reversed";
  std::vector<std::pair<int, int>> want;
  for (int m : c.mu) {
    want.emplace_back(m, 1);
    if (c.sign_switch) want.emplace_back(m, -1);
  }
  if (want.empty() || want.size() != c.cases.size())
    return "cases: accepted, but the parameters call for " + std::to_string(want.size()) +
           " cases and the certificate has " + std::to_string(c.cases.size());
  if (!(c.result_L > 0)) return "result: accepted with L <= 0";
  for (std::size_t ci = 0; ci < c.cases.size(); ++ci) {
    const CertCase& cs = c.cases[ci];
    if (cs.mu != want[ci].first || cs.eps_sign != want[ci].second)
      return "case " + std::to_string(ci) + ": accepted for a case the parameters do not ask for";
    if (!(c.result_L <= cs.L)) return "case " + std::to_string(ci) + ": result L above its L";
    if (auto e = tiling_failure(cs, ci)) return e;
    const double s = cs.eps_sign;
    const CaseData k{s * c.eps[0], c.eps[1], s * c.eps[2], c.eps[3], cs.mu, c.eta_lo, c.eta_hi};
    for (std::size_t bi = 0; bi < cs.boxes.size(); ++bi) {
      const CertBox& b = cs.boxes[bi];
      if (!(cs.L <= b.bound) || !(b.bound > 0))
        return box_text(ci, bi, b) + ": bound below the case's L, or not positive";
      for (const UnitPoint& p : samples(b, ci * 1000003 + bi)) {
        if (cs.det_sign * det_at<Fast>(k, p) >= b.bound) continue;
        const Exact v = cs.det_sign * det_at<Exact>(k, p);
        if (v >= b.bound) continue;
        return box_text(ci, bi, b) + ": det_sign*det(H_g_bar) = " + v.str(20) +
               " below the bound at unit point " + point_text(p);
      }
    }
  }
  return std::nullopt;
}

}  // namespace skateproof::fuzz
