#include "skateproof/checker/det_hg.hpp"

#include <algorithm>
#include <cmath>

#include "skateproof/checker/ball.hpp"

namespace skateproof::checker {
namespace {

/// Constants of (37) with ε1, ε3 carrying the case's sign; products rounded outward.
struct Consts {
  Ball e1, e2, e3, e4;
  Ball mu_term;  // (ε1 + ε3) μ
  Ball k3;       // ε1ε2/2: (ε1ε2/4) sin 2α1 = (ε1ε2/2) s1 c1
  Ball k4;       // ε1²ε2/6
  Ball k5;       // ε3ε4/2: (ε3ε4/4) sin 2α2 = (ε3ε4/2) s2 c2
  Ball k6;       // ε1ε4
  Ball one{1.0}, two{2.0};
};

/// det H̄_g at (α, η̄) from s_i = sin α_i, c_i = cos α_i. S is Ball or Dual.
///
/// Second transcription, derived by hand from (18)–(19), (35)–(37):
///   H̄_g = [[cos f3, −∂f1/∂α], [sin f3, −∂f2/∂α], [x4*, −∂f3/∂α]]  (row i holds −∂f_i/∂α;
///   the OCR of (18) swaps rows; rebuilt from (13), (15)),
///   f1 = fc1, f2 = fc4 + η̄ fc1²/2, f3 = atan w, w = fc3 + η̄ fc1, x4* = (fc2 + η̄)/(1+w²)^{3/2}.
/// Negating two columns leaves det unchanged; with D² = 1 + w², cos f3 = 1/D, sin f3 = w/D,
/// ∂f3/∂α = ∂w/∂α / D², expanding along the first column gives
///   det = [ (f2_1 w_2 − f2_2 w_1) − w (f1_1 w_2 − f1_2 w_1) + (fc2 + η̄)(f1_1 f2_2 − f1_2 f2_1) ] /
///   D³
/// (subscript j: ∂/∂α_j). tests/checker/det_hg_test.cpp compares this with the 3×3
/// determinant of finite differences of f.
template <class S>
S det_expr(const S& s1, const S& c1, const S& s2, const S& c2, const S& eta, const Consts& k) {
  // (37)
  const S fc1 = k.mu_term + (k.e1 * s1 + k.e3 * s2);
  const S fc2 = k.e2 * c1;
  const S fc3 = k.k3 * (s1 * c1) - k.e4 * c2;
  const S fc4 = k.k4 * (sqr(s1) * c1) - k.k5 * (s2 * c2) - k.k6 * (s1 * c2);
  // ∂(37)/∂α, by hand: d(s²c)/dα = s(2c² − s²), d(sc)/dα = c² − s².
  const S fc1_1 = k.e1 * c1;
  const S fc1_2 = k.e3 * c2;
  const S fc3_1 = k.k3 * (sqr(c1) - sqr(s1));
  const S fc3_2 = k.e4 * s2;
  const S fc4_1 = k.k4 * (s1 * (k.two * sqr(c1) - sqr(s1))) - k.k6 * (c1 * c2);
  const S fc4_2 = k.k6 * (s1 * s2) - k.k5 * (sqr(c2) - sqr(s2));
  // (36)
  const S w = fc3 + eta * fc1;
  const S f2_1 = fc4_1 + eta * (fc1 * fc1_1);
  const S f2_2 = fc4_2 + eta * (fc1 * fc1_2);
  const S w_1 = fc3_1 + eta * fc1_1;
  const S w_2 = fc3_2 + eta * fc1_2;
  const S n = (f2_1 * w_2 - f2_2 * w_1) - w * (fc1_1 * w_2 - fc1_2 * w_1) +
              (fc2 + eta) * (fc1_1 * f2_2 - fc1_2 * f2_1);
  const S d2 = k.one + sqr(w);
  return n / at_least_one(d2 * sqrt(d2));  // D³ ≥ 1
}

}  // namespace

struct DetHg::Impl {
  Consts k;
  Ball two_pi, eta_lo, eta_span;

  // Exact centre c and half-width r of dimension d of the box, in the variable's units.
  void centre_radius(const UnitBox& b, int d, Ball& c, Ball& r) const {
    const double cu = 0.5 * (b.lo[d] + b.hi[d]);  // exact: dyadic, ≤ 53 bits
    const double ru = 0.5 * (b.hi[d] - b.lo[d]);
    if (d < 2) {
      c = two_pi * Ball(cu);
      r = two_pi * Ball(ru);
    } else {
      c = eta_lo + eta_span * Ball(cu);
      r = eta_span * Ball(ru);
    }
  }

  static void sin_cos(const Ball& x, Ball& s, Ball& c) {
    arb_sin_cos(s.get(), c.get(), x.get(), kPrec);
  }

  Ball at(const Ball& a1, const Ball& a2, const Ball& eta) const {
    Ball s1, c1, s2, c2;
    sin_cos(a1, s1, c1);
    sin_cos(a2, s2, c2);
    return det_expr<Ball>(s1, c1, s2, c2, eta, k);
  }

  BoxBound bound(const UnitBox& b, int sign, double target) const {
    std::array<Ball, 3> c, r, x;
    for (int d = 0; d < 3; ++d) {
      centre_radius(b, d, c[d], r[d]);
      x[d] = widen(c[d], r[d]);
    }
    const Ball z, one(1.0);
    // Trigonometry at the exact centre m (tight: point balls) and over the box.
    Ball s1m, c1m, s2m, c2m, s1, c1, s2, c2;
    sin_cos(c[0], s1m, c1m);
    sin_cos(c[1], s2m, c2m);
    const Ball det_m = det_expr<Ball>(s1m, c1m, s2m, c2m, c[2], k);
    // With δ = x − m ∈ [−r, r] and ξ in the box:
    //   mean value: det(x) = det(m) + ∇det(ξ)·δ,
    //   Taylor:     det(x) = det(m) + ∇det(m)·δ + ½ δᵀ ∇²det(ξ) δ.
    // The mean-value form (first-order duals over the box) is tried first: it is ~5× cheaper
    // and enough for most cells; the Taylor form only where it falls short of the target.
    sin_cos(x[0], s1, c1);
    sin_cos(x[1], s2, c2);
    const Dual gb =
        det_expr<Dual>(Dual{s1, {c1, z, z}}, Dual{c1, {-s1, z, z}}, Dual{s2, {z, c2, z}},
                       Dual{c2, {z, -s2, z}}, Dual{x[2], {z, z, one}}, k);
    std::array<Ball, 3> dl;
    for (int d = 0; d < 3; ++d) dl[d] = zero_pm(r[d]);
    Ball mv = det_m;
    BoxBound out;
    out.evaluations = 1;
    // Split where the mean-value term is largest; where no term is finite, the widest side.
    double spread = -1, width = -1;
    bool finite = true;
    for (int i = 0; i < 3; ++i) {
      const Ball term = gb.d[i] * dl[i];
      mv = mv + term;
      const double sd = upper_abs_d(term);
      finite = finite && std::isfinite(sd);
      if (sd > spread) {
        spread = sd;
        out.widest = i;
      }
    }
    if (!finite)
      for (int d = 0; d < 3; ++d)
        if (b.hi[d] - b.lo[d] > width) {
          width = b.hi[d] - b.lo[d];
          out.widest = d;
        }
    out.lower = std::max(lower_of(mv, sign), lower_of(gb.v, sign));
    if (out.lower < target) {
      const Jet2 jb = det_expr<Jet2>(
          Jet2{s1, {c1, z, z}, {-s1, z, z, z, z, z}}, Jet2{c1, {-s1, z, z}, {-c1, z, z, z, z, z}},
          Jet2{s2, {z, c2, z}, {z, z, z, -s2, z, z}}, Jet2{c2, {z, -s2, z}, {z, z, z, -c2, z, z}},
          Jet2{x[2], {z, z, one}, {z, z, z, z, z, z}}, k);
      const Dual pm =
          det_expr<Dual>(Dual{s1m, {c1m, z, z}}, Dual{c1m, {-s1m, z, z}}, Dual{s2m, {z, c2m, z}},
                         Dual{c2m, {z, -s2m, z}}, Dual{c[2], {z, z, one}}, k);  // ∇det(m)
      Ball taylor = det_m;
      const Ball half(0.5);
      for (int i = 0; i < 3; ++i) {
        taylor = taylor + pm.d[i] * dl[i];
        for (int j = i; j < 3; ++j) {
          const Ball& hij = jb.h[kH[i][j]];
          if (i == j)
            taylor = taylor + half * (hij * sqr(dl[i]));  // δ_i² ∈ [0, r_i²]
          else
            taylor = taylor + hij * (dl[i] * dl[j]);  // two symmetric terms, each ½
        }
      }
      out.lower = std::max(out.lower, lower_of(taylor, sign));
    }
    const std::array<Ball, 3>& grad_box = gb.d;

    if (out.lower < target) {
      // Where sign·∂det/∂x_d > 0 (< 0) on the box, the minimum of sign·det lies on the
      // lower (upper) face in x_d: bound that face instead (a subset holding the minimum).
      UnitBox face = b;
      bool moved = false;
      for (int d = 0; d < 3; ++d) {
        const Ball sd = sign > 0 ? grad_box[d] : -grad_box[d];
        if (b.lo[d] == b.hi[d]) continue;
        if (arb_is_positive(sd.get())) {
          face.hi[d] = b.lo[d];
          moved = true;
        } else if (arb_is_negative(sd.get())) {
          face.lo[d] = b.hi[d];
          moved = true;
        }
      }
      if (moved) {
        const BoxBound f = bound(face, sign, target);
        out.lower = std::max(out.lower, f.lower);
        out.evaluations += f.evaluations;
      }
    }
    return out;
  }
};

DetHg::DetHg(const CaseParams& p) : impl_(new Impl) {
  Consts& k = impl_->k;
  const double s = p.eps_sign > 0 ? 1.0 : -1.0;
  k.e1 = Ball(s * p.eps1);  // sign flip is exact
  k.e2 = Ball(p.eps2);
  k.e3 = Ball(s * p.eps3);
  k.e4 = Ball(p.eps4);
  k.mu_term = (k.e1 + k.e3) * Ball(static_cast<double>(p.mu));
  k.k3 = k.e1 * k.e2 / Ball(2.0);
  k.k4 = k.e1 * k.e1 * k.e2 / Ball(6.0);
  k.k5 = k.e3 * k.e4 / Ball(2.0);
  k.k6 = k.e1 * k.e4;
  arb_const_pi(impl_->two_pi.get(), kPrec);
  arb_mul_2exp_si(impl_->two_pi.get(), impl_->two_pi.get(), 1);
  impl_->eta_lo = Ball(p.eta_lo);
  impl_->eta_span = Ball(p.eta_hi) - Ball(p.eta_lo);
}

DetHg::~DetHg() { delete impl_; }

BoxBound DetHg::lower_bound(const UnitBox& box, int sign, double target) const {
  return impl_->bound(box, sign, target);
}

std::array<double, 2> DetHg::at_point(double alpha1, double alpha2, double eta_bar) const {
  const Ball v = impl_->at(Ball(alpha1), Ball(alpha2), Ball(eta_bar));
  return {lower_of(v, 1), -lower_of(v, -1)};
}

std::array<double, 2> DetHg::at_unit_point(const std::array<double, 3>& u) const {
  UnitBox p;
  p.lo = p.hi = u;
  std::array<Ball, 3> c, r;
  for (int d = 0; d < 3; ++d) impl_->centre_radius(p, d, c[d], r[d]);
  const Ball v = impl_->at(c[0], c[1], c[2]);
  return {lower_of(v, 1), -lower_of(v, -1)};
}

bool confirm_bound(const DetHg& det, const UnitBox& box, int sign, double bound, int max_depth,
                   std::size_t max_evaluations, std::size_t& evaluations, double& best) {
  const BoxBound b = det.lower_bound(box, sign, bound);
  evaluations += b.evaluations;
  if (b.lower >= bound || max_depth == 0 || evaluations >= max_evaluations) {
    best = std::min(best, b.lower);
    return b.lower >= bound;
  }
  UnitBox left = box, right = box;
  const int d = b.widest;
  const double mid = 0.5 * (box.lo[d] + box.hi[d]);  // exact (dyadic)
  left.hi[d] = mid;
  right.lo[d] = mid;
  return confirm_bound(det, left, sign, bound, max_depth - 1, max_evaluations, evaluations, best) &&
         confirm_bound(det, right, sign, bound, max_depth - 1, max_evaluations, evaluations, best);
}

}  // namespace skateproof::checker
