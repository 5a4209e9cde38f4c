#include "skateproof/checker/det_closed.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "skateproof/checker/ball.hpp"
#include "skateproof/checker/case_consts.hpp"

namespace skateproof::checker {
namespace {

using D2 = DualN<2>;
using J2 = JetN<2>;

/// Constants of the closed form, ε1, ε3 carrying the case's sign; products rounded outward.
using Consts = CaseConsts;

/// The parts of det H̄_g that do not depend on η̄: N(α) (Coq Nc) and f_c1, f_c3 (37), from
/// s_i = sin α_i, c_i = cos α_i. S is Ball, D2 or J2.
template <class S>
struct Parts {
  S n, fc1, fc3;
};

template <class S>
Parts<S> parts(const S& s1, const S& c1, const S& s2, const S& c2, const Consts& k) {
  return {k.n0 + (k.n1 * (s1 * s2) - k.n2 * (c1 * (s1 * c2))), k.mu_term + (k.e1 * s1 + k.e3 * s2),
          k.k3 * (s1 * c1) - k.e4 * c2};
}

/// det H̄_g = N / (1 + w²)^{3/2}, w = f_c3 + η̄ f_c1 (Coq det_Hg_bar_Nd, Nd_Nc). 1 + w² by a
/// square (sqr ≥ 0), so the power's argument is ≥ 1 on every box.
template <class S>
S closed(const Parts<S>& p, const Ball& eta) {
  const S w = p.fc3 + eta * p.fc1;
  return p.n * rpow32(Ball(1.0) + sqr(w));
}

// Seeds: s_i, c_i and their derivatives in α (d sin = cos, d cos = −sin).
void seed(const Ball& s1, const Ball& c1, const Ball& s2, const Ball& c2, D2 (&x)[4]) {
  const Ball z;
  x[0] = D2{s1, {c1, z}, 1u};  // each of one variable (DualN::nz)
  x[1] = D2{c1, {-s1, z}, 1u};
  x[2] = D2{s2, {z, c2}, 2u};
  x[3] = D2{c2, {z, -s2}, 2u};
}
void seed(const Ball& s1, const Ball& c1, const Ball& s2, const Ball& c2, J2 (&x)[4]) {
  const Ball z;
  x[0] = J2{s1, {c1, z}, {-s1, z, z}};  // h: (00, 01, 11)
  x[1] = J2{c1, {-s1, z}, {-c1, z, z}};
  x[2] = J2{s2, {z, c2}, {z, z, -s2}};
  x[3] = J2{c2, {z, -s2}, {z, z, -c2}};
}

void sin_cos(const Ball& x, Ball& s, Ball& c) { arb_sin_cos(s.get(), c.get(), x.get(), kPrec); }

}  // namespace

struct DetClosed::Impl {
  Consts k;
  Ball two_pi;
  double eta_lo = 0, eta_hi = 0;
  Ball eta_lo_b, eta_span;

  // η̄ at unit coordinate u: exact at the ends of the range.
  Ball eta_at(double u) const {
    if (u == 0) return eta_lo_b;
    if (u == 1) return Ball(eta_hi);
    return eta_lo_b + eta_span * Ball(u);
  }
  Ball alpha_at(double u) const { return two_pi * Ball(u); }

  Ball value(double u1, double u2, const Ball& eta) const {
    Ball s1, c1, s2, c2;
    sin_cos(alpha_at(u1), s1, c1);
    sin_cos(alpha_at(u2), s2, c2);
    return closed(parts<Ball>(s1, c1, s2, c2, k), eta);
  }

  // Natural extension of sign·det over the whole box (α and η̄ intervals).
  double natural(const UnitBox& b, int sign) const {
    Ball s1, c1, s2, c2;
    sin_cos(two_pi * interval(b.lo[0], b.hi[0]), s1, c1);
    sin_cos(two_pi * interval(b.lo[1], b.hi[1]), s2, c2);
    const Ball eta = eta_lo_b + eta_span * interval(b.lo[2], b.hi[2]);
    return lower_of(closed(parts<Ball>(s1, c1, s2, c2, k), eta), sign);
  }

  /// Lower bound of sign·g over the α box of `b`, g(α) = det H̄_g(α, η̄_e) at the fixed end
  /// η̄_e of the box's η̄ cell (e = 0 lower, 1 upper). Sets `refuted` (with the point) when a
  /// point value is below `target` (and then stops early when `stop_on_refute`).
  struct Face {
    double lower = -std::numeric_limits<double>::infinity();
    int widest = 0;
    bool refuted = false;
    std::array<double, 3> point{};
    double value = 0;
    std::size_t evaluations = 0;
  };

  Face face(const UnitBox& b, int e, int sign, double target, bool stop_on_refute) const {
    Face out;
    out.evaluations = 1;
    const double ue = e == 0 ? b.lo[2] : b.hi[2];
    const Ball eta = eta_at(ue);
    std::array<Ball, 2> x, delta;  // α over the box; α − centre
    std::array<double, 2> mid, rad;
    for (int d = 0; d < 2; ++d) {
      x[d] = two_pi * interval(b.lo[d], b.hi[d]);
      mid[d] = 0.5 * (b.lo[d] + b.hi[d]);  // exact: dyadic
      rad[d] = 0.5 * (b.hi[d] - b.lo[d]);
    }
    Ball s1, c1, s2, c2;
    sin_cos(x[0], s1, c1);
    sin_cos(x[1], s2, c2);
    D2 sd[4];
    seed(s1, c1, s2, c2, sd);
    // Natural extension (value part) and gradient enclosure over the box.
    const D2 gb = closed(parts<D2>(sd[0], sd[1], sd[2], sd[3], k), eta);
    out.lower = lower_of(gb.v, sign);
    std::array<Ball, 2> grad;  // sign·∇g over the box
    double spread = -1;
    for (int d = 0; d < 2; ++d) {
      grad[d] = sign > 0 ? gb.d[d] : -gb.d[d];
      const double t = upper_abs_d(grad[d]) * rad[d];
      if (t > spread || !std::isfinite(t)) {
        spread = std::isfinite(t) ? t : std::numeric_limits<double>::infinity();
        out.widest = d;
      }
    }
    if (out.lower >= target) return out;

    auto point_check = [&](double u1, double u2, const Ball& v) {
      const double up = upper_of(v, sign);
      if (up < target && !out.refuted) {
        out.refuted = true;
        out.point = {u1, u2, ue};
        out.value = up;
      }
    };

    // Mean-value form at Baumann's centre c (the centre maximizing the form's lower bound):
    // g(x) ≥ g(c) + Σ_d min over the box of G_d (x_d − c_d), G = sign·∇g(box).
    std::array<double, 2> c;
    for (int d = 0; d < 2; ++d) {
      const double l = lower_of(grad[d], 1), u = upper_of(grad[d], 1);
      if (!(std::isfinite(l) && std::isfinite(u)) || rad[d] == 0)
        c[d] = mid[d];
      else if (l >= 0)
        c[d] = b.lo[d];
      else if (u <= 0)
        c[d] = b.hi[d];
      else
        c[d] = std::clamp((u * b.lo[d] - l * b.hi[d]) / (u - l), b.lo[d], b.hi[d]);
    }
    const Ball gc = value(c[0], c[1], eta);
    point_check(c[0], c[1], gc);
    Ball mv = sign > 0 ? gc : -gc;
    for (int d = 0; d < 2; ++d)
      mv = mv + lower_prod(grad[d], two_pi * (interval(b.lo[d], b.hi[d]) - Ball(c[d])));
    out.lower = std::max(out.lower, lower_of(mv, 1));
    if (out.lower >= target || (out.refuted && stop_on_refute)) return out;

    // Second-order Taylor form about the midpoint m, δ = α − m ∈ [−r, r]:
    // g(x) = g(m) + ∇g(m)·δ + ½ δᵀ ∇²g(ξ) δ, the Hessian enclosed over the box.
    Ball s1m, c1m, s2m, c2m;
    sin_cos(alpha_at(mid[0]), s1m, c1m);
    sin_cos(alpha_at(mid[1]), s2m, c2m);
    D2 sm[4];
    seed(s1m, c1m, s2m, c2m, sm);
    const D2 gm = closed(parts<D2>(sm[0], sm[1], sm[2], sm[3], k), eta);
    point_check(mid[0], mid[1], gm.v);
    if (out.refuted && stop_on_refute) return out;
    J2 sj[4];
    seed(s1, c1, s2, c2, sj);
    const J2 hb = closed(parts<J2>(sj[0], sj[1], sj[2], sj[3], k), eta);
    Ball taylor = sign > 0 ? gm.v : -gm.v;
    std::array<Ball, 2> r;
    for (int d = 0; d < 2; ++d) {
      r[d] = two_pi * Ball(rad[d]);
      delta[d] = zero_pm(r[d]);
      taylor = taylor + lower_prod(sign > 0 ? gm.d[d] : -gm.d[d], delta[d]);
    }
    const Ball half(0.5);
    for (int i = 0; i < 2; ++i)
      for (int j = i; j < 2; ++j) {
        const Ball& h = hb.h[static_cast<std::size_t>(kHess<2>.at[i][j])];
        const Ball hs = sign > 0 ? h : -h;
        if (i == j)  // ½ H_ii δ_i², δ_i² ∈ [0, r_i²]
          taylor = taylor + half * lower_prod(hs, interval(0, 1) * sqr(r[i]));
        else  // the two symmetric terms, each ½: H_ij δ_i δ_j, δ_i δ_j ∈ [−r_i r_j, r_i r_j]
          taylor = taylor + lower_prod(hs, zero_pm(r[i] * r[j]));
      }
    out.lower = std::max(out.lower, lower_of(taylor, 1));
    if (out.lower >= target) return out;

    // The same expansion, minimized in δ: with 2|δ0 δ1| ≤ (r1/r0) δ0² + (r0/r1) δ1²,
    // δᵀHδ ≥ Σ_i h_i δ_i², h_i = H_ii − |H01| r_j/r_i, so with G_i = |∂_i g(m)|,
    //   sign·g(x) ≥ sign·g(m) + Σ_i min_{0≤t≤r_i} (−G_i t + ½ h_i t²).
    // For h_i > 0 that minimum is −G_i²/(2h_i), or its value at t = r_i when G_i ≥ h_i r_i;
    // otherwise the value at r_i. Tight near an interior minimum, where G → 0.
    {
      Ball quad = sign > 0 ? gm.v : -gm.v;
      const Ball h01 = abs_upper(hb.h[static_cast<std::size_t>(kHess<2>.at[0][1])]);
      for (int i = 0; i < 2; ++i) {
        if (rad[i] == 0) continue;
        const int j = 1 - i;
        const Ball& hii = hb.h[static_cast<std::size_t>(kHess<2>.at[i][i])];
        Ball hi = Ball(lower_of(hii, sign));  // exact: a double
        if (rad[j] != 0) hi = hi - h01 * (r[j] / r[i]);
        const Ball h = Ball(lower_of(hi, 1));
        const Ball g = abs_upper(gm.d[i]);
        const Ball at_r = half * (h * sqr(r[i])) - g * r[i];  // f(r_i)
        if (lower_of(h, 1) > 0 && !arb_is_nonnegative((g - h * r[i]).get()))
          quad = quad - sqr(g) / (Ball(2.0) * h);
        else
          quad = quad + at_r;
      }
      out.lower = std::max(out.lower, lower_of(quad, 1));
      if (out.lower >= target) return out;
    }

    // Where sign·∂g/∂α_d > 0 (< 0) on the box, the minimum of sign·g lies on its lower
    // (upper) face in α_d: bound that face instead (a subset holding the minimum).
    UnitBox f = b;
    bool moved = false;
    for (int d = 0; d < 2; ++d) {
      if (rad[d] == 0) continue;
      if (arb_is_positive(grad[d].get())) {
        f.hi[d] = b.lo[d];
        moved = true;
      } else if (arb_is_negative(grad[d].get())) {
        f.lo[d] = b.hi[d];
        moved = true;
      }
    }
    if (moved) {
      const Face g = face(f, e, sign, target, stop_on_refute);
      out.evaluations += g.evaluations;
      out.lower = std::max(out.lower, g.lower);
      if (g.refuted) {
        out.refuted = true;
        out.point = g.point;
        out.value = g.value;
      }
    }
    return out;
  }

  // Confirms both η̄ ends still pending in `want` on the α box of b; bisects in α.
  void confirm(const UnitBox& b, std::array<bool, 2> want, int sign, double bound, int depth,
               std::size_t max_eval, Confirmation& c) const {
    std::array<bool, 2> left{false, false};
    int split = -1;
    for (int e = 0; e < 2; ++e) {
      if (!want[e] || c.refuted) continue;
      const Face f = face(b, e, sign, bound, true);
      c.evaluations += f.evaluations;
      if (f.refuted) {
        c.refuted = true;
        c.point = f.point;
        c.value = f.value;
        return;
      }
      if (f.lower >= bound) continue;
      if (depth == 0 || c.evaluations >= max_eval) {
        c.best = std::min(c.best, f.lower);
        c.confirmed = false;
        return;
      }
      left[e] = true;
      if (split < 0) split = f.widest;
    }
    if (split < 0) return;
    ++c.splits;
    UnitBox lo = b, hi = b;
    const double m = 0.5 * (b.lo[split] + b.hi[split]);  // exact (dyadic)
    lo.hi[split] = m;
    hi.lo[split] = m;
    confirm(lo, left, sign, bound, depth - 1, max_eval, c);
    if (!c.confirmed || c.refuted) return;
    confirm(hi, left, sign, bound, depth - 1, max_eval, c);
  }
};

DetClosed::DetClosed(const CaseParams& p) : impl_(new Impl) {
  impl_->k = case_consts(p);
  arb_const_pi(impl_->two_pi.get(), kPrec);
  arb_mul_2exp_si(impl_->two_pi.get(), impl_->two_pi.get(), 1);
  impl_->eta_lo = p.eta_lo;
  impl_->eta_hi = p.eta_hi;
  impl_->eta_lo_b = Ball(p.eta_lo);
  impl_->eta_span = Ball(p.eta_hi) - Ball(p.eta_lo);
}

DetClosed::~DetClosed() { delete impl_; }

std::array<double, 2> DetClosed::at_unit_point(const std::array<double, 3>& u) const {
  const Ball v = impl_->value(u[0], u[1], impl_->eta_at(u[2]));
  return {lower_of(v, 1), upper_of(v, 1)};
}

std::array<double, 2> DetClosed::numerator_at_unit_point(double u1, double u2) const {
  Ball s1, c1, s2, c2;
  sin_cos(impl_->alpha_at(u1), s1, c1);
  sin_cos(impl_->alpha_at(u2), s2, c2);
  const Ball n = parts<Ball>(s1, c1, s2, c2, impl_->k).n;
  return {lower_of(n, 1), upper_of(n, 1)};
}

BoxBound DetClosed::lower_bound(const UnitBox& box, int sign, double target) const {
  BoxBound out;
  out.lower = std::numeric_limits<double>::infinity();
  for (int e = 0; e < 2; ++e) {
    const Impl::Face f = impl_->face(box, e, sign, target, false);
    out.evaluations += f.evaluations;
    if (f.lower < out.lower) {
      out.lower = f.lower;
      out.widest = f.widest;
    }
  }
  // The end faces bound the box only for a positive bound (reduce_pos / reduce_neg need
  // 0 < L: with N of the other sign the extreme lies inside the η̄ range, at w = 0).
  // Otherwise fall back to the natural extension over the whole box, η̄ an interval.
  if (!(out.lower > 0)) out.lower = std::min(out.lower, impl_->natural(box, sign));
  return out;
}

Confirmation DetClosed::confirm(const UnitBox& box, int sign, double bound, int max_depth,
                                std::size_t max_evaluations) const {
  Confirmation c;
  if (!(bound > 0)) return c;  // the end-face reduction needs 0 < bound (reduce_pos / _neg)
  c.confirmed = true;
  c.best = std::numeric_limits<double>::infinity();
  impl_->confirm(box, {true, true}, sign, bound, max_depth, max_evaluations, c);
  if (c.refuted) c.confirmed = false;
  return c;
}

}  // namespace skateproof::checker
