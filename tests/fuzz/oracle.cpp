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
// The screen: a point passes on Fast only with a margin of 2^-100 relative to the bound, far
// above Fast's rounding error on these expressions (each a few dozen correctly rounded
// operations at 166 bits); anything closer is decided by Exact.
using Fast = mp::number<mp::mpfr_float_backend<50>>;     // ≈ 166 bits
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

/// The point's α, η̄ and the case's ε, μ as R, with sin and cos of α.
template <class R>
struct At {
  R a1, a2, eta, e1, e2, e3, e4, mu, s1, c1, s2, c2;
};
template <class R>
At<R> at(const CaseData& k, const UnitPoint& p) {
  using std::cos;
  using std::sin;
  const R two_pi = 2 * boost::math::constants::pi<R>();
  At<R> v;
  v.a1 = two_pi * to_r<R>(p.u[0]);
  v.a2 = two_pi * to_r<R>(p.u[1]);
  const R lo(k.eta_lo), hi(k.eta_hi);
  v.eta = lo + (hi - lo) * to_r<R>(p.u[2]);
  v.e1 = R(k.e1), v.e2 = R(k.e2), v.e3 = R(k.e3), v.e4 = R(k.e4), v.mu = R(k.mu);
  v.s1 = sin(v.a1), v.c1 = cos(v.a1), v.s2 = sin(v.a2), v.c2 = cos(v.a2);
  return v;
}

/// det H̄_g(α, η̄) = Nc(α) / (1 + w²)^{3/2} (Coq det_Hg_bar_Nc), with
/// Nc = ε1ε2ε3ε4/4 + (ε1²ε2ε4/3) s1 s2 − (ε1²ε2²ε3/12) c1 s1 c2,
/// w = fc3 + η̄ fc1, fc1 = ε1 (s1 + μ) + ε3 (s2 + μ), fc3 = (ε1ε2/4) sin 2α1 − ε4 c2 (37).
template <class R>
R det_at(const CaseData& k, const UnitPoint& p) {
  using std::sin;
  using std::sqrt;
  const At<R> v = at<R>(k, p);
  const R &a1 = v.a1, &eta = v.eta, &e1 = v.e1, &e2 = v.e2, &e3 = v.e3, &e4 = v.e4, &mu = v.mu;
  const R &s1 = v.s1, &c1 = v.c1, &s2 = v.s2, &c2 = v.c2;
  const R nc = e1 * e2 * e3 * e4 / 4 + e1 * e1 * e2 * e4 / 3 * s1 * s2 -
               e1 * e1 * e2 * e2 * e3 / 12 * c1 * s1 * c2;
  const R fc1 = e1 * (s1 + mu) + e3 * (s2 + mu);
  const R fc3 = e1 * e2 / 4 * sin(2 * a1) - e4 * c2;
  const R w = fc3 + eta * fc1;
  const R q = 1 + w * w;
  return nc / (q * sqrt(q));
}

/// The raw H̄_g of (18)–(19) at (α, η̄) with f = Ψ(f_c(α), η̄) (35)–(37): columns
/// (cos f3, sin f3, x4*) and −∂f_g/∂α, where f_g = (f_c1, f_c4 + η̄ f_c1²/2, atan w),
/// x4* = (f_c2 + η̄)/(1 + w²)^{3/2}. Not the closed forms the checker uses: this transcription
/// is the definition.
template <class R>
struct RawHg {
  R h[3][3];
  R det;
};
template <class R>
RawHg<R> raw_hg(const CaseData& k, const UnitPoint& p) {
  using std::atan;
  using std::cos;
  using std::sin;
  using std::sqrt;
  const At<R> v = at<R>(k, p);
  const R &a1 = v.a1, &a2 = v.a2, &eta = v.eta, &e1 = v.e1, &e2 = v.e2, &e3 = v.e3, &e4 = v.e4;
  const R &s1 = v.s1, &c1 = v.c1, &s2 = v.s2, &c2 = v.c2;
  const R fc1 = e1 * (s1 + v.mu) + e3 * (s2 + v.mu), fc2 = e2 * c1;
  const R fc3 = e1 * e2 / 4 * sin(2 * a1) - e4 * c2;
  // ∂f_c1/∂α, ∂f_c3/∂α, ∂f_c4/∂α of (37).
  const R da[2] = {e1 * c1, e3 * c2};
  const R dc[2] = {e1 * e2 / 2 * cos(2 * a1), e4 * s2};
  const R db[2] = {e1 * e1 * e2 / 6 * (2 * s1 * c1 * c1 - s1 * s1 * s1) - e1 * e4 * c1 * c2,
                   -e3 * e4 / 2 * cos(2 * a2) + e1 * e4 * s1 * s2};
  const R w = fc3 + eta * fc1, q = 1 + w * w;
  const R f3 = atan(w), x4 = (fc2 + eta) / (q * sqrt(q));
  RawHg<R> r;
  auto& h = r.h;
  h[0][0] = cos(f3), h[1][0] = sin(f3), h[2][0] = x4;
  for (int j = 0; j < 2; ++j) {
    h[0][1 + j] = -da[j];
    h[1][1 + j] = -(db[j] + eta * fc1 * da[j]);
    h[2][1 + j] = -(dc[j] + eta * da[j]) / q;
  }
  r.det = h[0][0] * (h[1][1] * h[2][2] - h[1][2] * h[2][1]) -
          h[0][1] * (h[1][0] * h[2][2] - h[1][2] * h[2][0]) +
          h[0][2] * (h[1][0] * h[2][1] - h[1][1] * h[2][0]);
  return r;
}

/// κ of controller (24) at (α, η̄) (docs/certificate.md): c = H̄_g⁻¹e3 by cofactors and the
/// determinant of the raw H̄_g, κ = (sqrt((W⁻¹)₁₁ cᵀWc) + |c1|)/2.
template <class R>
R kappa_at(const CaseData& k, const std::array<double, 6>& Wd, const UnitPoint& p) {
  using std::sqrt;
  const RawHg<R> r = raw_hg<R>(k, p);
  const auto& h = r.h;
  // H̄⁻¹e3 = (row 1 × row 2)/det.
  const R c[3] = {(h[0][1] * h[1][2] - h[0][2] * h[1][1]) / r.det,
                  (h[0][2] * h[1][0] - h[0][0] * h[1][2]) / r.det,
                  (h[0][0] * h[1][1] - h[0][1] * h[1][0]) / r.det};
  const R W11(Wd[0]), W12(Wd[1]), W13(Wd[2]), W22(Wd[3]), W23(Wd[4]), W33(Wd[5]);
  const R cwc = W11 * c[0] * c[0] + W22 * c[1] * c[1] + W33 * c[2] * c[2] +
                2 * (W12 * c[0] * c[1] + W13 * c[0] * c[2] + W23 * c[1] * c[2]);
  const R detW =
      W11 * (W22 * W33 - W23 * W23) - W12 * (W12 * W33 - W23 * W13) + W13 * (W12 * W23 - W22 * W13);
  const R w11_inv = (W22 * W33 - W23 * W23) / detW;
  return (sqrt(w11_inv * cwc) + abs(c[0])) / 2;
}

/// ‖H̄_g⁻¹‖_F at (α, η̄): the cofactors of the raw H̄_g over its determinant.
template <class R>
R inv_frob_at(const CaseData& k, const UnitPoint& p) {
  using std::sqrt;
  const RawHg<R> r = raw_hg<R>(k, p);
  const auto& h = r.h;
  R sum = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int r0 = (i + 1) % 3, r1 = (i + 2) % 3, c0 = (j + 1) % 3, c1 = (j + 2) % 3;
      const R cof = h[r0][c0] * h[r1][c1] - h[r0][c1] * h[r1][c0];
      sum += cof * cof;
    }
  return sqrt(sum) / abs(r.det);
}

/// |f_g|, |x4*| or |∂f_g/∂η̄| at (α, η̄), from (35)–(37) as written: f_g = (f_c1, f_c4 +
/// η̄ f_c1²/2, atan w), x4* = f4 + η̄ = (f_c2 + η̄)/(1 + w²)^{3/2}, and ∂f_g/∂η̄ =
/// (0, f_c1²/2, f_c1/(1 + w²)) by differentiating f_g in η̄.
template <class R>
R transverse_norm_at(const std::string& kind, const CaseData& k, const UnitPoint& p) {
  using std::atan;
  using std::sin;
  using std::sqrt;
  const At<R> v = at<R>(k, p);
  const R &a1 = v.a1, &a2 = v.a2, &eta = v.eta, &e1 = v.e1, &e2 = v.e2, &e3 = v.e3, &e4 = v.e4;
  const R &s1 = v.s1, &c1 = v.c1, &c2 = v.c2;
  const R fc1 = e1 * (s1 + v.mu) + e3 * (v.s2 + v.mu), fc2 = e2 * c1;
  const R fc3 = e1 * e2 / 4 * sin(2 * a1) - e4 * c2;
  const R fc4 = e1 * e1 * e2 / 6 * s1 * s1 * c1 - e3 * e4 / 4 * sin(2 * a2) - e1 * e4 * s1 * c2;
  const R w = fc3 + eta * fc1, q = 1 + w * w;
  if (kind == "f_g") {
    const R f2 = fc4 + eta * fc1 * fc1 / 2, f3 = atan(w);
    return sqrt(fc1 * fc1 + f2 * f2 + f3 * f3);
  }
  if (kind == "x4_star") return abs(fc2 + eta) / (q * sqrt(q));
  const R d2 = fc1 * fc1 / 2, d3 = fc1 / q;  // dfg_deta
  return sqrt(d2 * d2 + d3 * d3);
}

/// f12, sigma1, q0, beta1, beta0 at (α, η̄) (docs/certificate.md), from the definitions: the
/// raw H̄_g (its inverse by cofactors), f_g and x4* of (35)–(36), A_g = I + (f2, −f1, 0) e3ᵀ
/// (17), the class (M = u_r_max, M3 = u_r3_max, η̇ = eta_bar_dot_max) and K = sqrt(‖K_g‖₁
/// ‖K_g‖∞), the documented bound of ‖K_g‖₂:
///   σ1 = |A_g H̄_g e1|, ‖A_g‖ = (|f_12| + √(|f_12|² + 4))/2, ff = |∂f_g/∂η̄| η̇ + M + M3|f_12|,
///   q0 = ‖A_g‖ ff, β1 = |W^{1/2}H̄⁻¹e3| |e1ᵀH̄⁻¹| (‖A_g‖K + M3), β0 = the same with ff.
template <class R>
R lower_order_at(const std::string& kind, const CaseData& k, const CertQuestion& q,
                 const UnitPoint& p) {
  using std::atan;
  using std::cos;
  using std::sin;
  using std::sqrt;
  const At<R> v = at<R>(k, p);
  const R fc1 = v.e1 * (v.s1 + v.mu) + v.e3 * (v.s2 + v.mu), fc2 = v.e2 * v.c1;
  const R fc3 = v.e1 * v.e2 / 4 * sin(2 * v.a1) - v.e4 * v.c2;
  const R fc4 = v.e1 * v.e1 * v.e2 / 6 * v.s1 * v.s1 * v.c1 - v.e3 * v.e4 / 4 * sin(2 * v.a2) -
                v.e1 * v.e4 * v.s1 * v.c2;
  const R w = fc3 + v.eta * fc1, qd = 1 + w * w;
  const R f1 = fc1, f2 = fc4 + v.eta * fc1 * fc1 / 2, f3 = atan(w);
  const R x4 = (fc2 + v.eta) / (qd * sqrt(qd));
  const R f12 = sqrt(f1 * f1 + f2 * f2);
  if (kind == "f12") return f12;
  if (kind == "sigma1") {
    const R a = cos(f3) + f2 * x4, b = sin(f3) - f1 * x4;
    return sqrt(a * a + b * b + x4 * x4);
  }
  const R d2 = fc1 * fc1 / 2, d3 = fc1 / qd;
  const R a_norm = (f12 + sqrt(f12 * f12 + 4)) / 2;
  const R ff = sqrt(d2 * d2 + d3 * d3) * R(q.eta_bar_dot_max) + R(q.u_r_max) + R(q.u_r3_max) * f12;
  if (kind == "q0") return a_norm * ff;
  const RawHg<R> r = raw_hg<R>(k, p);
  const auto& h = r.h;
  R inv[3][3];  // H̄⁻¹ = adj/det, adj(i, j) = cofactor(j, i)
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int r0 = (j + 1) % 3, r1 = (j + 2) % 3, c0 = (i + 1) % 3, c1 = (i + 2) % 3;
      inv[i][j] = (h[r0][c0] * h[r1][c1] - h[r0][c1] * h[r1][c0]) / r.det;
    }
  const R W11(q.W[0]), W12(q.W[1]), W13(q.W[2]), W22(q.W[3]), W23(q.W[4]), W33(q.W[5]);
  const R c0 = inv[0][2], c1 = inv[1][2], c2 = inv[2][2];
  const R bw = sqrt(W11 * c0 * c0 + W22 * c1 * c1 + W33 * c2 * c2 +
                    2 * (W12 * c0 * c1 + W13 * c0 * c2 + W23 * c1 * c2));
  const R row1 = sqrt(inv[0][0] * inv[0][0] + inv[0][1] * inv[0][1] + inv[0][2] * inv[0][2]);
  if (kind == "beta0") return bw * row1 * ff;
  R n1 = 0, ninf = 0;
  for (int i = 0; i < 3; ++i) {
    R row = 0, col = 0;
    for (int j = 0; j < 3; ++j) row += abs(R(q.K[3 * i + j])), col += abs(R(q.K[3 * j + i]));
    if (row > ninf) ninf = row;
    if (col > n1) n1 = col;
  }
  return bw * row1 * (a_norm * sqrt(n1 * ninf) + R(q.u_r3_max));  // beta1
}

/// The quantity of a 3-D record at a point.
template <class R>
R norm_at(const std::string& kind, const CaseData& k, const CertQuestion& q, const UnitPoint& p) {
  if (kind == "inv_hg") return inv_frob_at<R>(k, p);
  if (kind == "f_g" || kind == "x4_star" || kind == "dfg_deta")
    return transverse_norm_at<R>(kind, k, p);
  return lower_order_at<R>(kind, k, q, p);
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

// A kappa24 record's claim: its case exists, its η̄ range lies in the domain, W_g is
// positive definite, its cells span the η̄ range and tile T², `upper` is the largest bound,
// and κ ≤ bound at sample points of each cell, η̄ sampled inside the range too (so the
// η̄-end reduction the checker relies on is tested, not assumed). A 3-D record's (inv_hg,
// f_g, x4_star, dfg_deta): the same without W_g, cells tiling T² × the η̄ range, its norm
// ≤ bound at sample points.
std::optional<std::string> constant_failure(const CertModel& c, std::size_t ki) {
  const CertConstant& k = c.constants[ki];
  const std::string name = "constant " + std::to_string(ki);
  if (k.case_index >= c.cases.size()) return name + ": accepted for a case that does not exist";
  if (!(k.eta_lo <= k.eta_hi) || k.eta_lo < c.eta_lo || k.eta_hi > c.eta_hi)
    return name + ": accepted with an eta_bar range outside the domain";
  const CertQuestion& q = c.question;
  if (k.eta_lo != q.eta_lo || k.eta_hi != q.eta_hi)
    return name + ": accepted over another eta_bar range than the question's";
  const bool kappa = k.kind == "kappa24";
  if (kappa && k.W != q.W) return name + ": accepted with another W_g than the question's";
  if (kappa) {
    using R = Fast;
    const R W11(k.W[0]), W12(k.W[1]), W13(k.W[2]), W22(k.W[3]), W23(k.W[4]), W33(k.W[5]);
    const R m2 = W11 * W22 - W12 * W12;
    const R detW = W11 * (W22 * W33 - W23 * W23) - W12 * (W12 * W33 - W23 * W13) +
                   W13 * (W12 * W23 - W22 * W13);
    if (!(W11 > 0 && m2 > 0 && detW > 0)) return name + ": accepted with W_g not positive definite";
  }
  CertCase as_case;
  double hi = 0;
  for (const CertBox& b : k.boxes) {
    if (kappa && (b.level[2] != 0 || b.index[2] != 0))
      return name + ": accepted with a cell inside eta_bar";
    hi = std::max(hi, b.bound);
    as_case.boxes.push_back(b);
  }
  if (k.upper != hi) return name + ": accepted with upper not the largest bound";
  if (auto e = tiling_failure(as_case, ki)) return name + ": " + *e;
  const CertCase& cs = c.cases[k.case_index];
  const double s = cs.eps_sign;
  const CaseData d{s * c.eps[0], c.eps[1], s * c.eps[2], c.eps[3], cs.mu, k.eta_lo, k.eta_hi};
  for (std::size_t bi = 0; bi < k.boxes.size(); ++bi) {
    const CertBox& b = k.boxes[bi];
    for (const UnitPoint& p : samples(b, 7777777 + ki * 1000003 + bi)) {
      const Fast fast = kappa ? kappa_at<Fast>(d, k.W, p) : norm_at<Fast>(k.kind, d, q, p);
      if (fast <= Fast(b.bound) * (1 - std::ldexp(1.0, -100))) continue;
      const Exact v = kappa ? kappa_at<Exact>(d, k.W, p) : norm_at<Exact>(k.kind, d, q, p);
      if (v <= b.bound) continue;
      return name + " box " + std::to_string(bi) + ": " + k.kind + " = " + v.str(20) +
             " above the bound at unit point " + point_text(p);
    }
  }
  return std::nullopt;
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
        if (cs.det_sign * det_at<Fast>(k, p) >= Fast(b.bound) * (1 + std::ldexp(1.0, -100)))
          continue;
        const Exact v = cs.det_sign * det_at<Exact>(k, p);
        if (v >= b.bound) continue;
        return box_text(ci, bi, b) + ": det_sign*det(H_g_bar) = " + v.str(20) +
               " below the bound at unit point " + point_text(p);
      }
    }
  }
  for (std::size_t ki = 0; ki < c.constants.size(); ++ki)
    if (auto e = constant_failure(c, ki)) return e;
  if (!c.constants.empty()) {
    // The question: controller (24), |η̄| ≤ E inside the domain, class constants ≥ 0, and of
    // each of the ten kinds exactly one record per case.
    const CertQuestion& q = c.question;
    if (q.step1 != 24) return "question: accepted for a controller other than (24)";
    if (!(q.eta_hi >= 0) || q.eta_lo != -q.eta_hi || q.eta_lo < c.eta_lo || q.eta_hi > c.eta_hi)
      return "question: accepted with a range that is not |eta_bar| <= E inside the domain";
    if (!(q.u_r_max >= 0 && q.u_r3_max >= 0 && q.eta_bar_dot_max >= 0 && q.eps_g >= 0))
      return "question: accepted with a negative class constant";
    const char* kinds[] = {"kappa24", "inv_hg", "f_g", "x4_star", "dfg_deta",
                           "f12",     "sigma1", "q0",  "beta1",   "beta0"};
    for (std::size_t ci = 0; ci < c.cases.size(); ++ci)
      for (const char* kind : kinds) {
        std::size_t n = 0;
        for (const auto& k : c.constants) n += k.case_index == ci && k.kind == kind;
        if (n != 1)
          return "constants: accepted with " + std::to_string(n) + " " + kind +
                 " records for case " + std::to_string(ci);
      }
  }
  return std::nullopt;
}

}  // namespace skateproof::fuzz
