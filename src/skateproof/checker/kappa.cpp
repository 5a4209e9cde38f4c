#include "skateproof/checker/kappa.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <type_traits>

#include "skateproof/checker/ball.hpp"
#include "skateproof/checker/case_consts.hpp"
#include "skateproof/checker/iv.hpp"

namespace skateproof::checker {
namespace {

using D2 = DualN<2>;

using KConsts = CaseConsts;

/// The constant type of a formula's value type S: Ball for Ball and its duals, Iv for Iv
/// and its duals (iv.hpp). The formulas below are written once for both arithmetics.
template <class S>
struct ConstOfT {
  using type = Ball;
};
template <>
struct ConstOfT<Iv> {
  using type = Iv;
};
template <std::size_t n>
struct ConstOfT<IvDualN<n>> {
  using type = Iv;
};
template <class S>
using ConstOf = typename ConstOfT<S>::type;

template <class C>
struct WConstsT {
  C w11, w12, w13, w22, w23, w33, w11_inv;  // w11_inv = (W⁻¹)₁₁
  bool positive_definite = false;           // leading minors > 0, proven
  bool diagonal = false;                    // w12 = w13 = w23 = 0 exactly
};
using WConsts = WConstsT<Ball>;

WConsts w_consts(const SymMat3& W) {
  WConsts w;
  w.w11 = Ball(W[0]), w.w12 = Ball(W[1]), w.w13 = Ball(W[2]);
  w.w22 = Ball(W[3]), w.w23 = Ball(W[4]), w.w33 = Ball(W[5]);
  const Ball cof11 = w.w22 * w.w33 - w.w23 * w.w23;
  const Ball m2 = w.w11 * w.w22 - w.w12 * w.w12;
  const Ball det = w.w11 * cof11 - w.w12 * (w.w12 * w.w33 - w.w23 * w.w13) +
                   w.w13 * (w.w12 * w.w23 - w.w22 * w.w13);
  w.positive_definite =
      arb_is_positive(w.w11.get()) && arb_is_positive(m2.get()) && arb_is_positive(det.get());
  if (w.positive_definite) w.w11_inv = cof11 / det;
  w.diagonal = W[1] == 0 && W[2] == 0 && W[4] == 0;
  return w;
}

/// The question's class constants and gains as balls (lower_order_sq).
template <class C>
struct ClassT {
  WConstsT<C> w;
  C M, M3, eta_dot, K;
};
using ClassBalls = ClassT<Ball>;

/// The outward Iv enclosures of the constants (Arb: outside an IvRounding scope).
CaseConstsT<Iv> to_iv(const KConsts& k) {
  CaseConstsT<Iv> r;
  r.e1 = to_iv(k.e1), r.e2 = to_iv(k.e2), r.e3 = to_iv(k.e3), r.e4 = to_iv(k.e4);
  r.mu_term = to_iv(k.mu_term), r.k3 = to_iv(k.k3);
  r.n0 = to_iv(k.n0), r.n1 = to_iv(k.n1), r.n2 = to_iv(k.n2);
  r.p1 = to_iv(k.p1), r.p2 = to_iv(k.p2), r.p3 = to_iv(k.p3);
  return r;
}
WConstsT<Iv> to_iv(const WConsts& w) {
  return {to_iv(w.w11), to_iv(w.w12),     to_iv(w.w13),        to_iv(w.w22), to_iv(w.w23),
          to_iv(w.w33), to_iv(w.w11_inv), w.positive_definite, w.diagonal};
}
ClassT<Iv> to_iv(const ClassBalls& c) {
  ClassT<Iv> r;
  r.w = to_iv(c.w);
  r.M = to_iv(c.M), r.M3 = to_iv(c.M3), r.eta_dot = to_iv(c.eta_dot), r.K = to_iv(c.K);
  return r;
}

/// sign·N intersected with [L, ∞) (L ≤ |det H̄_g| ≤ |N|, the case's verified bound): the
/// value part only (for a dual, the function is unchanged, so its derivative stays valid).
Ball floor_at(const Ball& x, double L) {
  const double lo = lower_of(x, 1);
  if (lo >= L) return x;
  const double hi = upper_of(x, 1);
  if (!std::isfinite(hi) || hi < L) return x;  // an empty intersection is impossible: keep x
  return interval(L, hi);
}
Iv floor_at(const Iv& x, double L) {
  if (x.inf() >= L) return x;
  const double hi = x.sup();
  if (!std::isfinite(hi) || hi < L) return x;
  return {L, hi};
}
template <std::size_t n>
DualN<n> floor_at(const DualN<n>& x, double L) {
  return {floor_at(x.v, L), x.d, x.nz};
}
template <std::size_t n>
IvDualN<n> floor_at(const IvDualN<n>& x, double L) {
  return {floor_at(x.v, L), x.d, x.nz};
}

/// c·|N| = (A d^{3/2}, B d, C d) divided by sign·N, and the two smooth parts of κ:
/// x0 = c1 and q = cᵀ W c.
template <class S>
struct KParts {
  S x0, q;
};

/// The cofactors of (19) at (α, η̄), shared by κ, ‖H̄_g⁻¹‖_F and β1, β0 (kappa.hpp): f_c(α)
/// (37), its α-derivatives a, g, b of f_c1, f_c3, f_c4, A = a1 b2 − a2 b1, B = b2 − a2 f_c3,
/// C = a1 f_c3 − b1, G = a1 g2 − a2 g1, P = b1 g2 − b2 g1, d = 1 + w² (w = f_c3 + η̄ f_c1), and
/// n = sign·N(α) floored at L. E is the type of η̄ (a Ball at an end face, or S).
template <class S, class E>
struct Cof {
  S n, F1, F2, F3, a0, a1, g0, g1, b0, b1, A, B, C, G, P, d;
  using Cst = ConstOf<S>;
  template <class KC>
  Cof(const S& s1, const S& c1, const S& s2, const S& c2, const E& eta, const KC& k, int sign,
      double L)
      : n(floor_at(
            Cst(static_cast<double>(sign)) * (k.n0 + (k.n1 * (s1 * s2) - k.n2 * (c1 * (s1 * c2)))),
            L)),
        F1(k.mu_term + (k.e1 * s1 + k.e3 * s2)),
        F2(k.e2 * c1),
        F3(k.k3 * (s1 * c1) - k.e4 * c2),
        a0(k.e1 * c1),
        a1(k.e3 * c2),
        g0(k.k3 * (sqr(c1) - sqr(s1))),  // ∂f_c3/∂α: (ε1ε2/2) cos 2α1, ε4 s2
        g1(k.e4 * s2),
        b0(k.p1 * (s1 * (Cst(2.0) * sqr(c1) - sqr(s1))) - k.p3 * (c1 * c2)),
        b1(k.p3 * (s1 * s2) - k.p2 * (sqr(c2) - sqr(s2))),
        A(a0 * b1 - a1 * b0),
        B(b1 - a1 * F3),
        C(a0 * F3 - b0),
        G(a0 * g1 - a1 * g0),
        P(b0 * g1 - b1 * g0),
        d(at_least_one(Cst(1.0) + sqr(F3 + eta * F1))) {}

  /// c = H̄_g⁻¹ e3 = (A d^{3/2}, B d, C d)/n and cᵀ W c (for a diagonal W, whose
  /// off-diagonal entries are exactly 0, without the cross terms: they are exactly 0).
  template <class W>
  KParts<S> kappa_parts(const W& w) const {
    const S x0 = A * d * sqrt(d) / n, x1 = B * d / n, x2 = C * d / n;
    const S diag = w.w11 * sqr(x0) + w.w22 * sqr(x1) + w.w33 * sqr(x2);
    if (w.diagonal) return {x0, diag};
    return {x0, diag + Cst(2.0) * (w.w12 * (x0 * x1) + w.w13 * (x0 * x2) + w.w23 * (x1 * x2))};
  }
  /// n² |e1ᵀH̄_g⁻¹|² (row 1 of N H̄_g⁻¹, kappa.hpp), the √d and d^{3/2} entries squared as
  /// d (·)² and d³ (·)².
  S row1_sq_n2(const E& eta) const {
    return d * (sqr(P + eta * (F1 * G - A)) + sqr(G)) + sqr(d) * d * sqr(A);
  }
};

template <class S, class KC, class W>
KParts<S> kparts(const S& s1, const S& c1, const S& s2, const S& c2, const ConstOf<S>& eta,
                 const KC& k, const W& w, int sign, double L) {
  return Cof<S, ConstOf<S>>(s1, c1, s2, c2, eta, k, sign, L).kappa_parts(w);
}

void sin_cos(const Ball& x, Ball& s, Ball& c) { arb_sin_cos(s.get(), c.get(), x.get(), kPrec); }

/// ‖H̄_g⁻¹‖_F² = Σ (N H̄_g⁻¹)ᵢⱼ² / N² (kappa.hpp), the squares of the √d and d^{3/2} entries
/// taken as d (·)² and d³ (·)² (no square root). Indices: a0, a1 = ∂f_c1/∂α1, ∂f_c1/∂α2, etc.
template <class S, class KC>
S inv_frob_sq(const S& s1, const S& c1, const S& s2, const S& c2, const S& eta, const KC& k,
              int sign, double L) {
  const Cof<S, S> f(s1, c1, s2, c2, eta, k, sign, L);
  const S &F1 = f.F1, &F2 = f.F2, &F3 = f.F3, &a0 = f.a0, &a1 = f.a1, &g0 = f.g0, &g1 = f.g1,
          &b0 = f.b0, &b1 = f.b1;
  const S d2 = sqr(f.d);
  const S m10 = (F3 * g1 - F2 * b1) + eta * (F3 * a1 + F1 * g1 - F1 * (F2 * a1) - b1);
  const S m20 = (F2 * b0 - F3 * g0) + eta * (F1 * (F2 * a0) + b0 - F3 * a0 - F1 * g0);
  const S row2 = sqr(m10) + sqr(a1 * F2 - g1) + d2 * sqr(f.B);
  const S row3 = sqr(m20) + sqr(g0 - a0 * F2) + d2 * sqr(f.C);
  return (f.row1_sq_n2(eta) + row2 + row3) / sqr(f.n);
}

/// √x for x ≥ 0 known (a sum of squares whose ball may dip below 0 by rounding): the root of
/// x's non-negative part. Where x's ball reaches 0 the derivative is unbounded, so the
/// mean-value form fails there and the natural extension decides.
Ball nn_sqrt(const Ball& x) {
  Ball y = x;
  arb_nonnegative_part(y.get(), y.get());
  return sqrt(y);
}
using checker::nn_sqrt;  // Iv's (iv.hpp)
template <std::size_t n>
DualN<n> nn_sqrt(const DualN<n>& x) {
  DualN<n> y = x;
  arb_nonnegative_part(y.v.get(), y.v.get());
  return sqrt(y);
}

/// The lower-order terms of §6 and |f_12|, σ1, squared (kappa.hpp), with f = Ψ(f_c(α), η̄)
/// (35)–(36): f1 = F1, f2 = F4 + η̄ F1²/2, f3 = atan w, x4* = (F2 + η̄)/d^{3/2},
/// cos f3 = 1/√d, sin f3 = w/√d, and
///   |f_12|² = f1² + f2²,  |∂f_g/∂η̄| = |(0, F1²/2, F1/d)|,  ‖A_g‖ = (|f_12| + √(|f_12|² + 4))/2,
///   σ1² = |A_g H̄_g e1|² = (cos f3 + f2 x4*)² + (sin f3 − f1 x4*)² + x4*²  (A_g = I + n e3ᵀ,
///         n = (f2, −f1, 0), H̄_g e1 = (cos f3, sin f3, x4*)),
///   ff = |∂f_g/∂η̄| η̇ + M + M3 |f_12|,  q0 = ‖A_g‖ ff,
///   β1 = |b| |e1ᵀH̄_g⁻¹| (‖A_g‖ K + M3),  β0 = |b| |e1ᵀH̄_g⁻¹| ff,  |b|² = cᵀ W c (c = H̄_g⁻¹e3),
///   ρ22 = |e1ᵀH̄_g⁻¹| |A_g e3| ff,  |A_g e3|² = |(f2, −f1, 1)|² = 1 + |f_12|².
template <class S, class KC, class CB>
S lower_order_sq(NormKind kind, const S& s1, const S& c1, const S& s2, const S& c2, const S& eta,
                 const KC& k, const CB& cb, int sign, double L, S* beta0 = nullptr) {
  using C = ConstOf<S>;
  const S F1 = k.mu_term + (k.e1 * s1 + k.e3 * s2);
  const S F4 = k.p1 * (sqr(s1) * c1) - (k.p2 * (s2 * c2) + k.p3 * (s1 * c2));
  const S F1sq = sqr(F1);
  const S f2 = F4 + C(0.5) * (eta * F1sq);
  const S f12sq = F1sq + sqr(f2);
  if (kind == NormKind::kF12) return f12sq;
  // d = 1 + w², w = F3 + η̄ F1 (Cof computes the same d, with the same operations).
  auto d_of = [&](const S& F3) { return at_least_one(C(1.0) + sqr(F3 + eta * F1)); };
  if (kind == NormKind::kSigma1) {
    // Expanded with cos² f3 + sin² f3 = 1 and x4* = y d^{−3/2}, y = F2 + η̄:
    // σ1² = (1 + w²)/d + 2 x4* (f2 − w f1)/√d + x4*² (1 + |f_12|²)
    //     = 1 + 2 y (f2 − w F1)/d² + y² (1 + |f_12|²)/d³.
    const S F3 = k.k3 * (s1 * c1) - k.e4 * c2;
    const S w = F3 + eta * F1;
    const S d = at_least_one(C(1.0) + sqr(w));
    const S y = k.e2 * c1 + eta;  // F2 + η̄
    return C(1.0) + (C(2.0) * (y * (f2 - w * F1)) / at_least_one(sqr(d)) +
                     sqr(y * rpow32(d)) * (C(1.0) + f12sq));
  }
  const S f12 = nn_sqrt(f12sq);
  const S a_norm = C(0.5) * (f12 + sqrt(C(4.0) + f12sq));
  // ff and the cofactors only for the kinds that use them (β1 has no ff, q0 no cofactors).
  auto ff = [&](const S& d) {
    return cb.eta_dot * nn_sqrt(C(0.25) * sqr(F1sq) + sqr(F1 / d)) + (cb.M + cb.M3 * f12);
  };
  if (kind == NormKind::kQ0) return sqr(a_norm * ff(d_of(k.k3 * (s1 * c1) - k.e4 * c2)));
  const Cof<S, S> f(s1, c1, s2, c2, eta, k, sign, L);
  const S r1_sq = f.row1_sq_n2(eta) / sqr(f.n);  // |e1ᵀH̄⁻¹|²
  if (kind == NormKind::kRho22) return r1_sq * (C(1.0) + f12sq) * sqr(ff(f.d));
  const S b_r1_sq = f.kappa_parts(cb.w).q * r1_sq;  // |b|² |e1ᵀH̄⁻¹|²
  if (kind == NormKind::kBeta1) {
    // β0² too where asked (NormClaim::confirm_with_beta0): its own operations, on the
    // common factor |b|²|e1ᵀH̄⁻¹|² computed once.
    if (beta0 != nullptr) *beta0 = b_r1_sq * sqr(ff(f.d));
    return b_r1_sq * sqr(cb.M3 + cb.K * a_norm);
  }
  return b_r1_sq * sqr(ff(f.d));  // kBeta0
}

/// The three Appendix norms of the transverse values (35)–(37) alone, squared (det_hg.cpp's
/// reading of (36)): with F = f_c(α), w = F3 + η̄ F1, d = 1 + w²,
///   |f_g|² = F1² + (F4 + η̄ F1²/2)² + atan(w)²,   x4*² = (F2 + η̄)²/d³,
///   |∂f_g/∂η̄|² = |(0, F1²/2, F1/d)|² = F1⁴/4 + F1²/d²,
/// with F4 = (ε1²ε2/6) s1² c1 − (ε3ε4/4) sin 2α2 − ε1ε4 s1 c2 = p1 s1² c1 − p2 s2 c2 − p3 s1 c2.
template <class S, class KC>
S transverse_norm_sq(NormKind kind, const S& s1, const S& c1, const S& s2, const S& c2,
                     const S& eta, const KC& k) {
  using C = ConstOf<S>;
  const S F1 = k.mu_term + (k.e1 * s1 + k.e3 * s2);
  const S F3 = k.k3 * (s1 * c1) - k.e4 * c2;
  const S w = F3 + eta * F1;
  switch (kind) {
    case NormKind::kFg: {
      // Arb only (atan): NormClaim never evaluates kFg on intervals (on_intervals).
      if constexpr (std::is_same_v<C, Ball>) {
        const S F4 = k.p1 * (sqr(s1) * c1) - (k.p2 * (s2 * c2) + k.p3 * (s1 * c2));
        return sqr(F1) + sqr(F4 + C(0.5) * (eta * sqr(F1))) + sqr(atan(w));
      } else {
        return C::largest() * sqr(F1);  // unbounded: never a confirmation
      }
    }
    // d ∈ [1, ·] is a ball whose products with itself may reach below 0 (midpoint-radius), so
    // it is only ever divided by, or raised to −3/2 (rpow32), never multiplied by itself.
    case NormKind::kX4: {
      const S d = at_least_one(C(1.0) + sqr(w));
      return sqr((k.e2 * c1 + eta) * rpow32(d));
    }
    default: {  // kDfDeta
      const S d = at_least_one(C(1.0) + sqr(w));
      return C(0.25) * sqr(sqr(F1)) + sqr(F1 / d);
    }
  }
}

// κ from upper bounds of cᵀWc and |c1|: (sqrt((W⁻¹)₁₁ q) + |c1|)/2, rounded up.
double kappa_upper(double q_up, double x0_abs_up, const WConsts& w) {
  if (!(std::isfinite(q_up) && std::isfinite(x0_abs_up)))
    return std::numeric_limits<double>::infinity();
  const Ball q = Ball(std::max(q_up, 0.0));
  return upper_of((sqrt(w.w11_inv * q) + Ball(x0_abs_up)) / Ball(2.0), 1);
}

// The bisection step of the 3-D engines (NormClaim, Kappa22): at the depth or evaluation
// budget the box stays unconfirmed with its weakest bound `upper`; otherwise it is halved
// across `axis` (exact: dyadic) and `again` confirms each half, the second only while the
// first held.
template <class Again>
void bisect(const UnitBox& b, int axis, double upper, int depth, std::size_t max_eval,
            Confirmation& c, const Again& again) {
  if (depth == 0 || c.evaluations >= max_eval) {
    c.best = std::max(c.best, upper);
    c.confirmed = false;
    return;
  }
  ++c.splits;
  const auto w = static_cast<std::size_t>(axis);
  UnitBox lo = b, hi = b;
  const double m = 0.5 * (b.lo[w] + b.hi[w]);
  lo.hi[w] = m;
  hi.lo[w] = m;
  again(lo);
  if (!c.confirmed || c.refuted) return;
  again(hi);
}

// The unit coordinates of the 3-D claims: α = 2π u1, 2π u2, η̄ = eta_lo + eta_span u3.
struct UnitMap {
  Ball two_pi, eta_lo, eta_span;
  void set_unit_map(const CaseParams& p) {
    arb_const_pi(two_pi.get(), kPrec);
    arb_mul_2exp_si(two_pi.get(), two_pi.get(), 1);
    eta_lo = Ball(p.eta_lo);
    eta_span = Ball(p.eta_hi) - Ball(p.eta_lo);
  }
  Ball eta_at(const Ball& u3) const { return eta_lo + eta_span * u3; }

  /// A box's centre and half-widths in unit coordinates (exact: dyadic), and sin, cos of α1,
  /// α2 and η̄ on it as first-order duals in (u1, u2, u3).
  struct BoxDuals {
    std::array<double, 3> mid, rad;
    DualN<3> s1, c1, s2, c2, eta;
  };
  /// sin, cos of α1, α2 and η̄ over a box, as balls (the natural extension's arguments).
  struct BoxBalls {
    Ball s1, c1, s2, c2, eta;
  };
  BoxBalls balls(const UnitBox& b) const {
    BoxBalls x;
    sin_cos(two_pi * interval(b.lo[0], b.hi[0]), x.s1, x.c1);
    sin_cos(two_pi * interval(b.lo[1], b.hi[1]), x.s2, x.c2);
    x.eta = eta_at(interval(b.lo[2], b.hi[2]));
    return x;
  }
  BoxDuals duals(const UnitBox& b, const BoxBalls& v) const {
    BoxDuals x;
    for (std::size_t d = 0; d < 3; ++d) {
      x.mid[d] = 0.5 * (b.lo[d] + b.hi[d]);
      x.rad[d] = 0.5 * (b.hi[d] - b.lo[d]);
    }
    // Each depends on one variable only (DualN::nz): α1, α2, η̄.
    const Ball z, one(1.0);
    x.s1 = {v.s1, {v.c1, z, z}, 1u};
    x.c1 = {v.c1, {-v.s1, z, z}, 1u};
    x.s2 = {v.s2, {z, v.c2, z}, 2u};
    x.c2 = {v.c2, {z, -v.s2, z}, 2u};
    x.eta = {v.eta, {z, z, one}, 4u};
    return x;
  }
  BoxDuals duals(const UnitBox& b) const { return duals(b, balls(b)); }
};

}  // namespace

struct Kappa::Impl {
  using ID2 = IvDualN<2>;
  KConsts k;
  WConsts w;
  bool valid = false;
  int sign = 1;
  double L = 0;
  Ball two_pi, eta[2];
  // k, w, 2π and the two ends outward as intervals (the faces are evaluated on them).
  CaseConstsT<Iv> ki{};
  WConstsT<Iv> wi{};
  Iv two_pi_i{0.0}, eta_i[2]{Iv(0.0), Iv(0.0)};

  // sin, cos of α1, α2 over [lo, hi] (a point where lo = hi): Arb, converted outward (so
  // never inside an IvRounding scope).
  std::array<Iv, 4> sc(const std::array<double, 2>& lo, const std::array<double, 2>& hi) const {
    Ball s1, c1, s2, c2;
    sin_cos(two_pi * (lo[0] == hi[0] ? Ball(lo[0]) : interval(lo[0], hi[0])), s1, c1);
    sin_cos(two_pi * (lo[1] == hi[1] ? Ball(lo[1]) : interval(lo[1], hi[1])), s2, c2);
    return {to_iv(s1), to_iv(c1), to_iv(s2), to_iv(c2)};
  }
  KParts<Iv> parts(const std::array<Iv, 4>& x, int e) const {
    return kparts<Iv>(x[0], x[1], x[2], x[3], eta_i[e], ki, wi, sign, L);
  }
  // κ = (sqrt((W⁻¹)₁₁ q) + |c1|)/2 over intervals.
  Iv kappa_of(const KParts<Iv>& v) const {
    return (CGAL::sqrt(wi.w11_inv * v.q) + CGAL::abs(v.x0)) / Iv(2.0);
  }
  // The natural extension of κ over the α box at the end e.
  std::array<double, 2> enclose(const std::array<double, 2>& lo, const std::array<double, 2>& hi,
                                int e) const {
    const std::array<Iv, 4> x = sc(lo, hi);
    const IvRounding scope;
    const Iv kap = kappa_of(parts(x, e));
    return {checker::lo(kap), up(kap)};
  }

  KParts<Ball> at_point(double u1, double u2, int e) const {
    Ball s1, c1, s2, c2;
    sin_cos(two_pi * Ball(u1), s1, c1);
    sin_cos(two_pi * Ball(u2), s2, c2);
    return kparts<Ball>(s1, c1, s2, c2, eta[e], k, w, sign, L);
  }

  struct Face {
    double upper = std::numeric_limits<double>::infinity();
    int widest = 0;
    bool refuted = false;
    double u1 = 0, u2 = 0, value = 0;
  };

  // Upper bound of κ on the α box [lo, hi] (unit coordinates) at the η̄ end e: the better of
  // the natural extension and the mean-value form at the centre, for q and c1 each. In
  // intervals (iv.hpp) on Arb's sin, cos converted outward; κ's upper end from the upper
  // ends of q and |c1| in Arb (kappa_upper), outside the rounding scope.
  Face face(const std::array<double, 2>& lo, const std::array<double, 2>& hi, int e,
            double bound) const {
    Face out;
    std::array<double, 2> mid, rad;
    for (int d = 0; d < 2; ++d) {
      mid[d] = 0.5 * (lo[d] + hi[d]);  // exact: dyadic
      rad[d] = 0.5 * (hi[d] - lo[d]);
    }
    out.widest = rad[1] > rad[0] ? 1 : 0;
    const std::array<Iv, 4> x = sc(lo, hi);
    std::optional<IvRounding> scope;
    scope.emplace();
    // The natural extension first: the duals' value parts are the same operations, so where
    // it suffices their gradient cannot change the verdict.
    const KParts<Iv> nb = parts(x, e);
    double q_up = up(nb.q), x_up = abs_up(nb.x0);
    scope.reset();
    out.upper = kappa_upper(q_up, x_up, w);
    if (out.upper <= bound) return out;
    const std::array<Iv, 4> xm = sc(mid, mid);
    scope.emplace();
    const Iv z(0.0);
    const ID2 ds1{x[0], {x[1], z}, 1u}, dc1{x[1], {-x[0], z}, 1u}, ds2{x[2], {z, x[3]}, 2u},
        dc2{x[3], {z, -x[2]}, 2u};  // each of one variable (IvDualN::nz)
    const KParts<ID2> nat = kparts<ID2>(ds1, dc1, ds2, dc2, eta_i[e], ki, wi, sign, L);
    // Mean-value form about the centre m: f(X) ⊂ f(m) + Σ ∇f(X)_d · 2π[−r_d, r_d].
    const KParts<Iv> cm = parts(xm, e);
    // κ(m) from below: a claim under it is false.
    const double kap = checker::lo(kappa_of(cm));
    if (kap > bound) {
      out.refuted = true;
      out.u1 = mid[0];
      out.u2 = mid[1];
      out.value = kap;
      return out;
    }
    Iv q_mv = cm.q, x_mv = cm.x0;
    for (std::size_t d = 0; d < 2; ++d) {
      const Iv delta = zero_pm(two_pi_i, rad[d]);
      q_mv = q_mv + nat.q.d[d] * delta;
      x_mv = x_mv + nat.x0.d[d] * delta;
    }
    q_up = std::min(q_up, up(q_mv));
    x_up = std::min(x_up, abs_up(x_mv));
    scope.reset();
    out.upper = std::min(out.upper, kappa_upper(q_up, x_up, w));
    return out;
  }

  void confirm(const std::array<double, 2>& lo, const std::array<double, 2>& hi,
               std::array<bool, 2> want, double bound, int depth, std::size_t max_eval,
               Confirmation& c) const {
    std::array<bool, 2> left{false, false};
    int split = -1;
    for (int e = 0; e < 2; ++e) {
      if (!want[e]) continue;
      const Face f = face(lo, hi, e, bound);
      ++c.evaluations;
      if (f.refuted) {
        c.refuted = true;
        c.confirmed = false;
        c.point = {f.u1, f.u2, static_cast<double>(e)};
        c.value = f.value;
        return;
      }
      if (f.upper <= bound) continue;
      if (depth == 0 || c.evaluations >= max_eval) {
        c.best = std::max(c.best, f.upper);
        c.confirmed = false;
        return;
      }
      left[static_cast<std::size_t>(e)] = true;
      if (split < 0) split = f.widest;
    }
    if (split < 0) return;
    ++c.splits;
    std::array<double, 2> lo2 = lo, hi1 = hi;
    const double m = 0.5 * (lo[static_cast<std::size_t>(split)] +
                            hi[static_cast<std::size_t>(split)]);  // exact (dyadic)
    hi1[static_cast<std::size_t>(split)] = m;
    lo2[static_cast<std::size_t>(split)] = m;
    confirm(lo, hi1, left, bound, depth - 1, max_eval, c);
    if (!c.confirmed || c.refuted) return;
    confirm(lo2, hi, left, bound, depth - 1, max_eval, c);
  }
};

Kappa::Kappa(const CaseParams& p, const SymMat3& W, int det_sign, double L) : impl_(new Impl) {
  impl_->k = case_consts(p);
  const WConsts& w = impl_->w = w_consts(W);
  if (w.positive_definite) impl_->valid = upper_of(w.w11 * w.w11_inv, 1) <= 25.0;
  impl_->sign = det_sign > 0 ? 1 : -1;
  impl_->L = L;
  arb_const_pi(impl_->two_pi.get(), kPrec);
  arb_mul_2exp_si(impl_->two_pi.get(), impl_->two_pi.get(), 1);
  impl_->eta[0] = Ball(p.eta_lo);
  impl_->eta[1] = Ball(p.eta_hi);
  impl_->ki = to_iv(impl_->k);
  impl_->wi = to_iv(w);
  impl_->two_pi_i = to_iv(impl_->two_pi);
  impl_->eta_i[0] = to_iv(impl_->eta[0]);
  impl_->eta_i[1] = to_iv(impl_->eta[1]);
}

Kappa::~Kappa() { delete impl_; }

bool Kappa::end_reduction_valid() const { return impl_->valid; }

std::array<double, 2> Kappa::at_unit_point(double u1, double u2, int e) const {
  const KParts<Ball> v = impl_->at_point(u1, u2, e);
  Ball ax;
  arb_abs(ax.get(), v.x0.get());
  const Ball kap = (sqrt(impl_->w.w11_inv * v.q) + ax) / Ball(2.0);
  return {lower_of(kap, 1), upper_of(kap, 1)};
}

std::array<double, 2> Kappa::enclose(const UnitBox& box, int e) const {
  return impl_->enclose({box.lo[0], box.lo[1]}, {box.hi[0], box.hi[1]}, e);
}

Confirmation Kappa::confirm(const UnitBox& box, double bound, int max_depth,
                            std::size_t max_evaluations) const {
  Confirmation c;
  if (!impl_->valid || !(bound >= 0) || !std::isfinite(bound)) return c;
  c.confirmed = true;
  c.best = -std::numeric_limits<double>::infinity();
  impl_->confirm({box.lo[0], box.lo[1]}, {box.hi[0], box.hi[1]}, {true, true}, bound, max_depth,
                 max_evaluations, c);
  if (c.refuted) c.confirmed = false;
  return c;
}

// The NormClaim engine's two arithmetics over a scalar S: Arb balls (kFg, whose atan has no
// interval form here) and CGAL intervals (iv.hpp: every other kind). D is S's first-order
// dual; Scope is the rounding mode S's operations need (none for Arb, upward for Iv).
template <class S>
struct Arith;
template <>
struct Arith<Ball> {
  using D = DualN<3>;
  struct Scope {};
};
template <>
struct Arith<Iv> {
  using D = IvDualN<3>;
  using Scope = IvRounding;
};

double up(const Ball& x) { return upper_of(x, 1); }
double abs_up(const Ball& x) { return upper_abs_d(x); }

struct NormClaim::Impl : UnitMap {
  NormKind kind = NormKind::kInvHg;
  // The case's constants and the question's class, in each arithmetic: as balls, and
  // outward as intervals.
  template <class C>
  struct Consts {
    CaseConstsT<C> k;
    ClassT<C> cb;
  };
  Consts<Ball> arb;
  Consts<Iv> iv{};
  Iv two_pi_i{0.0}, eta_lo_i{0.0}, eta_span_i{0.0};  // the unit map, outward
  int sign = 1;
  double L = 0;

  bool on_intervals() const { return kind != NormKind::kFg; }

  template <class C>
  const Consts<C>& consts() const {
    if constexpr (std::is_same_v<C, Ball>)
      return arb;
    else
      return iv;
  }

  // The square of the norm (the engine below bounds it: no square root in the enclosures).
  template <class S>
  S norm_sq(const S& s1, const S& c1, const S& s2, const S& c2, const S& eta) const {
    const auto& c = consts<ConstOf<S>>();
    switch (kind) {
      case NormKind::kInvHg:
        return inv_frob_sq<S>(s1, c1, s2, c2, eta, c.k, sign, L);
      case NormKind::kFg:
      case NormKind::kX4:
      case NormKind::kDfDeta:
        return transverse_norm_sq<S>(kind, s1, c1, s2, c2, eta, c.k);
      default:
        return lower_order_sq<S>(kind, s1, c1, s2, c2, eta, c.k, c.cb, sign, L);
    }
  }

  // The K claims evaluated together: K = 1, the record's norm²; K = 2 (kind kBeta1 only),
  // β1² and β0² of the same case and question, sharing their common factor.
  // Only the claims `want` are computed (the others are left 0 and never read); each claim by
  // the same operations whether computed with the other or alone.
  template <std::size_t K, class S>
  std::array<S, K> values(const std::array<bool, K>& want, const S& s1, const S& c1, const S& s2,
                          const S& c2, const S& eta) const {
    if constexpr (K == 1) {
      return {norm_sq<S>(s1, c1, s2, c2, eta)};
    } else {
      static_assert(K == 2);
      const auto& c = consts<ConstOf<S>>();
      std::array<S, 2> out;
      if (!want[0]) {
        out[1] = lower_order_sq<S>(NormKind::kBeta0, s1, c1, s2, c2, eta, c.k, c.cb, sign, L);
        return out;
      }
      out[0] = lower_order_sq<S>(NormKind::kBeta1, s1, c1, s2, c2, eta, c.k, c.cb, sign, L,
                                 want[1] ? &out[1] : nullptr);
      return out;
    }
  }

  // sin, cos of α1, α2 over a box or at a point: Arb, then (for Iv) converted outward. They
  // call Arb, so never inside a Scope.
  template <class S>
  struct SinCos {
    S s1, c1, s2, c2;
  };
  template <class S>
  static SinCos<S> convert(const SinCos<Ball>& b) {
    if constexpr (std::is_same_v<S, Ball>)
      return b;
    else
      return {to_iv(b.s1), to_iv(b.c1), to_iv(b.s2), to_iv(b.c2)};
  }
  template <class S>
  SinCos<S> box_sc(const UnitBox& b) const {
    SinCos<Ball> x;
    sin_cos(two_pi * interval(b.lo[0], b.hi[0]), x.s1, x.c1);
    sin_cos(two_pi * interval(b.lo[1], b.hi[1]), x.s2, x.c2);
    return convert<S>(x);
  }
  template <class S>
  SinCos<S> point_sc(const std::array<double, 3>& u) const {
    SinCos<Ball> x;
    sin_cos(two_pi * Ball(u[0]), x.s1, x.c1);
    sin_cos(two_pi * Ball(u[1]), x.s2, x.c2);
    return convert<S>(x);
  }
  // η̄ over the unit range [a, b] (a point when a = b); inside S's Scope.
  template <class S>
  S eta_over(double a, double b) const {
    if constexpr (std::is_same_v<S, Ball>)
      return eta_at(a == b ? Ball(a) : interval(a, b));
    else
      return eta_lo_i + eta_span_i * Iv(a, b);
  }
  // The step of the mean-value form in direction d: 2π[−r, r] in α, eta_span·[−r, r] in η̄.
  template <class S>
  S step(std::size_t d, double r) const {
    if constexpr (std::is_same_v<S, Ball>)
      return zero_pm((d < 2 ? two_pi : eta_span) * Ball(r));
    else
      return zero_pm(d < 2 ? two_pi_i : eta_span_i, r);
  }

  template <std::size_t K, class S>
  std::array<S, K> at_point(const std::array<double, 3>& u, const std::array<bool, K>& want) const {
    const SinCos<S> x = point_sc<S>(u);
    [[maybe_unused]] const typename Arith<S>::Scope scope;
    return values<K, S>(want, x.s1, x.c1, x.s2, x.c2, eta_over<S>(u[2], u[2]));
  }

  template <class S>
  using Grad = std::array<S, 3>;

  // What one evaluation found, per claim.
  template <std::size_t K, class S>
  struct Eval {
    std::array<double, K> upper;  // of the norm² on the box
    std::array<int, K> widest{};
    std::array<bool, K> refuted{};
    std::array<double, K> value{};  // lower bound of the norm at the centre when refuted
    std::array<Grad<S>, K> grad;    // an enclosure of ∇f over the box (for its halves)
    std::array<bool, K> have_grad{};
  };

  // The claims' bounds: the norm is ≤ bound on the box where its square's upper end is
  // ≤ limit = bound² rounded down; it is refuted where the centre's norm² is above bound²
  // (above its upper end sq_up for an interval).
  template <std::size_t K>
  struct Bounds {
    std::array<Ball, K> sq;
    std::array<double, K> limit, sq_up;
    explicit Bounds(const std::array<double, K>& bound) {
      for (std::size_t i = 0; i < K; ++i) {
        sq[i] = sqr(Ball(bound[i]));
        limit[i] = lower_of(sq[i], 1);
        sq_up[i] = upper_of(sq[i], 1);
      }
    }
  };
  template <std::size_t K>
  static bool above(const Ball& cm, const Bounds<K>& bd, std::size_t i) {
    return arb_gt(cm.get(), bd.sq[i].get());
  }
  template <std::size_t K>
  static bool above(const Iv& cm, const Bounds<K>& bd, std::size_t i) {
    return lo(cm) > bd.sq_up[i];
  }
  // The norm's lower bound from its square's enclosure.
  static double norm_lower(const Ball& sq) { return lower_of(sqrt(sq), 1); }
  static double norm_lower(const Iv& sq) { return lo(CGAL::sqrt(sq)); }

  // The mean-value form about the centre m with the gradient enclosure g over the box:
  // f(X) ⊂ f(m) + Σ g_d · Δ_d, Δ = 2π[−r, r] in α and eta_span·[−r, r] in η̄. `widest`
  // (if given) receives the direction whose term is widest.
  template <class S>
  S mean_value(const S& cm, const Grad<S>& g, const std::array<double, 3>& rad, int* widest) const {
    S mv = cm;
    double w = -1;
    for (std::size_t d = 0; d < 3; ++d) {
      const S term = g[d] * step<S>(d, rad[d]);
      mv = mv + term;
      const double t = abs_up(term);
      if (widest != nullptr && t > w) w = t, *widest = static_cast<int>(d);
    }
    return mv;
  }

  // The box's sin, cos and η̄ as duals in (u1, u2, u3), each of one variable (DualN::nz).
  template <class S>
  struct Duals {
    typename Arith<S>::D s1, c1, s2, c2, eta;
  };
  template <class S>
  static Duals<S> duals(const SinCos<S>& v, const S& eta) {
    const S z(0.0), one(1.0);
    return {{v.s1, {v.c1, z, z}, 1u},
            {v.c1, {-v.s1, z, z}, 1u},
            {v.s2, {z, v.c2, z}, 2u},
            {v.c2, {z, -v.s2, z}, 2u},
            {eta, {z, z, one}, 4u}};
  }

  // Per claim wanted, the better of the natural extension and the mean-value form at the
  // centre, of the square.
  //
  // Cheap sufficient tests first, each ending the evaluation of a claim where it suffices
  // (none can change the verdict of the tests after it, which still run where it does not):
  // - the natural extension alone: the value part of the dual evaluation is the same
  //   sequence of operations, so the gradient (several times its cost) is not computed where
  //   it is enough;
  // - for a half of a bisected box, the mean-value form with the gradient enclosure of the
  //   enclosing box (`outer`: it encloses ∇f over every sub-box), about the half's centre;
  // - then the half's own gradient, as before.
  // The Arb calls (sin, cos) run before each Scope, the arithmetic of S inside it.
  template <std::size_t K, class S>
  Eval<K, S> eval(const UnitBox& b, const Bounds<K>& bd, std::array<bool, K> left,
                  const std::array<const Grad<S>*, K>& outer) const {
    using D = typename Arith<S>::D;
    using Scope = typename Arith<S>::Scope;
    Eval<K, S> out;
    out.upper.fill(std::numeric_limits<double>::infinity());
    auto any = [&] { return std::find(left.begin(), left.end(), true) != left.end(); };
    std::array<double, 3> mid, rad;
    for (std::size_t d = 0; d < 3; ++d) {
      mid[d] = 0.5 * (b.lo[d] + b.hi[d]);  // exact: dyadic
      rad[d] = 0.5 * (b.hi[d] - b.lo[d]);
    }
    const SinCos<S> v = box_sc<S>(b);
    std::optional<Scope> scope;
    scope.emplace();
    const S eta = eta_over<S>(b.lo[2], b.hi[2]);
    const std::array<S, K> nb = values<K, S>(left, v.s1, v.c1, v.s2, v.c2, eta);
    for (std::size_t i = 0; i < K; ++i) {
      if (!left[i]) continue;
      out.upper[i] = up(nb[i]);
      left[i] = out.upper[i] > bd.limit[i];
    }
    if (!any()) return out;
    scope.reset();
    const SinCos<S> cv = point_sc<S>(mid);
    scope.emplace();
    const std::array<S, K> cm =
        values<K, S>(left, cv.s1, cv.c1, cv.s2, cv.c2, eta_over<S>(mid[2], mid[2]));
    for (std::size_t i = 0; i < K; ++i) {
      if (!left[i]) continue;
      if (above(cm[i], bd, i)) {  // norm² > bound² at the centre
        out.refuted[i] = true;
        out.value[i] = norm_lower(cm[i]);
        left[i] = false;
      } else if (outer[i] != nullptr) {
        out.upper[i] = std::min(out.upper[i], up(mean_value<S>(cm[i], *outer[i], rad, nullptr)));
        left[i] = out.upper[i] > bd.limit[i];
      }
    }
    if (!any()) return out;
    const Duals<S> x = duals<S>(v, eta);
    const std::array<D, K> nat = values<K, D>(left, x.s1, x.c1, x.s2, x.c2, x.eta);
    for (std::size_t i = 0; i < K; ++i) {
      if (!left[i]) continue;
      out.upper[i] = std::min(out.upper[i], up(nat[i].v));
      out.upper[i] =
          std::min(out.upper[i], up(mean_value<S>(cm[i], nat[i].d, rad, &out.widest[i])));
      out.grad[i] = nat[i].d;
      out.have_grad[i] = true;
    }
    return out;
  }

  // Confirms the claims `want` on b, each into its own Confirmation, exactly as each would be
  // alone: a claim the evaluation leaves open is bisected across its own widest mean-value
  // term until the depth or its evaluation budget ends it, as `bisect` does for one claim,
  // the second half only while the first held. The open claims go on together while they
  // split across the same axis, and each alone from where they do not.
  template <std::size_t K, class S>
  void confirm(const UnitBox& b, const Bounds<K>& bd, std::array<bool, K> want, int depth,
               std::size_t max_eval, const std::array<Confirmation*, K>& c,
               const std::array<const Grad<S>*, K>& outer) const {
    const Eval<K, S> e = eval<K, S>(b, bd, want, outer);
    int axis = -1;
    for (std::size_t i = 0; i < K; ++i) {
      if (!want[i]) continue;
      Confirmation& ci = *c[i];
      ++ci.evaluations;
      want[i] = false;
      if (e.refuted[i]) {
        ci.refuted = true;
        ci.confirmed = false;
        for (std::size_t d = 0; d < 3; ++d) ci.point[d] = 0.5 * (b.lo[d] + b.hi[d]);
        ci.value = e.value[i];
      } else if (e.upper[i] > bd.limit[i]) {
        if (depth == 0 || ci.evaluations >= max_eval) {
          ci.best = std::max(ci.best, e.upper[i]);
          ci.confirmed = false;
        } else {
          ++ci.splits;
          want[i] = true;
          if (axis < 0) axis = e.widest[i];
          if (e.widest[i] != axis) axis = -2;  // the open claims split differently
        }
      }
    }
    if (axis == -1) return;
    std::array<const Grad<S>*, K> g;
    for (std::size_t i = 0; i < K; ++i) g[i] = e.have_grad[i] ? &e.grad[i] : outer[i];
    auto halves = [&](int a) {
      const auto w = static_cast<std::size_t>(a);
      std::array<UnitBox, 2> h{b, b};
      const double m = 0.5 * (b.lo[w] + b.hi[w]);  // exact: dyadic
      h[0].hi[w] = m;
      h[1].lo[w] = m;
      return h;
    };
    if constexpr (K > 1) {
      if (axis == -2) {
        // Each open claim alone on its own halves (still evaluated by this claim set's
        // `values`, which computes claim i as claim i).
        for (std::size_t i = 0; i < K; ++i) {
          if (!want[i]) continue;
          const auto h = halves(e.widest[i]);
          std::array<bool, K> only{};
          only[i] = true;
          confirm<K, S>(h[0], bd, only, depth - 1, max_eval, c, g);
          if (c[i]->confirmed && !c[i]->refuted)
            confirm<K, S>(h[1], bd, only, depth - 1, max_eval, c, g);
        }
        return;
      }
    }
    const auto [lo, hi] = halves(axis);
    confirm<K, S>(lo, bd, want, depth - 1, max_eval, c, g);
    bool more = false;
    for (std::size_t i = 0; i < K; ++i) {
      want[i] = want[i] && c[i]->confirmed && !c[i]->refuted;
      more = more || want[i];
    }
    if (more) confirm<K, S>(hi, bd, want, depth - 1, max_eval, c, g);
  }

  // confirm from the top, in the claim's arithmetic.
  template <std::size_t K>
  void confirm_top(const UnitBox& b, const Bounds<K>& bd, const std::array<bool, K>& want,
                   int depth, std::size_t max_eval, const std::array<Confirmation*, K>& c) const {
    if (on_intervals())
      confirm<K, Iv>(b, bd, want, depth, max_eval, c, {});
    else
      confirm<K, Ball>(b, bd, want, depth, max_eval, c, {});
  }

  // The natural extension of the norm over b, in the claim's arithmetic.
  template <class S>
  std::array<double, 2> enclose(const UnitBox& b) const {
    const SinCos<S> v = box_sc<S>(b);
    [[maybe_unused]] const typename Arith<S>::Scope scope;
    const S sq = values<1, S>({true}, v.s1, v.c1, v.s2, v.c2, eta_over<S>(b.lo[2], b.hi[2]))[0];
    if constexpr (std::is_same_v<S, Ball>)
      return {lower_of(nn_sqrt(sq), 1), upper_of(nn_sqrt(sq), 1)};
    else
      return {lo(nn_sqrt(sq)), up(nn_sqrt(sq))};
  }

  // The public confirm's start and end for one claim.
  static Confirmation start(double bound) {
    Confirmation c;
    if (!(bound >= 0) || !std::isfinite(bound)) return c;
    c.confirmed = true;
    c.best = -std::numeric_limits<double>::infinity();
    return c;
  }
  static void finish(Confirmation& c) {
    if (c.refuted) c.confirmed = false;
    if (!c.confirmed && !c.refuted && std::isfinite(c.best))
      c.best = upper_of(sqrt(Ball(std::max(c.best, 0.0))), 1);  // the norm, not its square
  }
};

NormClaim::NormClaim(NormKind kind, const CaseParams& p, int det_sign, double L,
                     const ClassConsts& q)
    : impl_(new Impl) {
  impl_->kind = kind;
  impl_->arb.k = case_consts(p);
  impl_->arb.cb.w = w_consts(q.W);
  impl_->arb.cb.M = Ball(q.u_r_max);
  impl_->arb.cb.M3 = Ball(q.u_r3_max);
  impl_->arb.cb.eta_dot = Ball(q.eta_bar_dot_max);
  impl_->arb.cb.K = Ball(q.K_norm);
  impl_->sign = det_sign > 0 ? 1 : -1;
  impl_->L = L;
  impl_->set_unit_map(p);
  impl_->iv = {to_iv(impl_->arb.k), to_iv(impl_->arb.cb)};
  impl_->two_pi_i = to_iv(impl_->two_pi);
  impl_->eta_lo_i = to_iv(impl_->eta_lo);
  impl_->eta_span_i = to_iv(impl_->eta_span);
}

NormClaim::~NormClaim() { delete impl_; }

std::array<double, 2> NormClaim::at_unit_point(const std::array<double, 3>& u) const {
  const Ball v = sqrt(impl_->at_point<1, Ball>(u, {true})[0]);
  return {lower_of(v, 1), upper_of(v, 1)};
}

std::array<double, 2> NormClaim::enclose(const UnitBox& box) const {
  return impl_->on_intervals() ? impl_->enclose<Iv>(box) : impl_->enclose<Ball>(box);
}

Confirmation NormClaim::confirm(const UnitBox& box, double bound, int max_depth,
                                std::size_t max_evaluations) const {
  Confirmation c = Impl::start(bound);
  if (!c.confirmed) return c;
  impl_->confirm_top<1>(box, Impl::Bounds<1>({bound}), {true}, max_depth, max_evaluations, {&c});
  Impl::finish(c);
  return c;
}

std::array<Confirmation, 2> NormClaim::confirm_with_beta0(const UnitBox& box, double bound1,
                                                          double bound0, int max_depth,
                                                          std::size_t max_evaluations) const {
  std::array<Confirmation, 2> c{Impl::start(bound1), Impl::start(bound0)};
  if (impl_->kind != NormKind::kBeta1) {
    c[0] = c[1] = Confirmation{};
    return c;
  }
  impl_->confirm_top<2>(box, Impl::Bounds<2>({bound1, bound0}), {c[0].confirmed, c[1].confirmed},
                        max_depth, max_evaluations, {&c[0], &c[1]});
  for (Confirmation& x : c) Impl::finish(x);
  return c;
}

struct Kappa22::Impl : UnitMap {
  using D3 = DualN<3>;
  KConsts k;
  Ball M3, inv_k, inv_k3, kk, k3;  // K_g = diag(kk, kk, k3)
  int sign = 1;
  double L = 0;

  /// The four branches at (α, η̄), index 2s + t: u_r3 = M3 (s = 0) or −M3 (s = 1), and
  /// (|K^{−1/2}c||K^{−1/2}d| + cᵀK⁻¹d)/2 (t = 0) or with − (t = 1) (kappa.hpp).
  template <class S>
  std::array<S, 4> branches(const S& s1, const S& c1, const S& s2, const S& c2,
                            const S& eta) const {
    const Cof<S, S> f(s1, c1, s2, c2, eta, k, sign, L);
    // f1 = f_c1, f2 = f_c4 + η̄ f_c1²/2 (36), with f_c4 as in lower_order_sq.
    const S F4 = k.p1 * (sqr(s1) * c1) - (k.p2 * (s2 * c2) + k.p3 * (s1 * c2));
    const S f1 = f.F1;
    const S f2 = F4 + Ball(0.5) * (eta * sqr(f.F1));
    // r = H̄_g⁻ᵀ e1: row 1 of N H̄_g⁻¹ = ((P + η̄(f_c1 G − A))√d, −G√d, A d^{3/2}), over n.
    const S rd = sqrt(f.d);
    const S r0 = (f.P + eta * (f.F1 * f.G - f.A)) * rd / f.n;
    const S r1 = -(f.G * rd / f.n);
    const S r2 = f.A * (f.d * rd) / f.n;
    // |K^{−1/2}d|², d = A_g e3 = (f2, −f1, 1).
    const S dd = inv_k3 + inv_k * (sqr(f1) + sqr(f2));
    std::array<S, 4> out;
    for (std::size_t s = 0; s < 2; ++s) {
      const Ball u = s == 0 ? M3 : -M3;
      // c = Mᵀ r, M = A_g⁻¹ K_g + u Ĵ = [[k, u, −f2 k3], [−u, k, f1 k3], [0, 0, k3]].
      const S c0 = kk * r0 - u * r1;
      const S c1v = u * r0 + kk * r1;
      const S c2v = k3 * ((r2 - f2 * r0) + f1 * r1);
      const S cc = inv_k * (sqr(c0) + sqr(c1v)) + inv_k3 * sqr(c2v);
      const S cd = inv_k * (c0 * f2 - c1v * f1) + inv_k3 * c2v;
      const S prod = nn_sqrt(cc * dd);
      out[2 * s] = Ball(0.5) * (prod + cd);
      out[2 * s + 1] = Ball(0.5) * (prod - cd);
    }
    return out;
  }

  std::array<Ball, 4> at_point(const std::array<double, 3>& u) const {
    Ball s1, c1, s2, c2;
    sin_cos(two_pi * Ball(u[0]), s1, c1);
    sin_cos(two_pi * Ball(u[1]), s2, c2);
    return branches<Ball>(s1, c1, s2, c2, eta_at(Ball(u[2])));
  }

  struct Eval {
    std::array<bool, 4> left{};  // the branches not confirmed on the box
    double upper = -std::numeric_limits<double>::infinity();  // the largest of theirs
    int widest = 0;
    bool refuted = false;
    double value = 0;  // a branch's lower bound at the centre, when refuted
  };

  // Per branch wanted: the better of the natural extension and the mean-value form at the
  // centre; a branch above the bound at the centre refutes the claim.
  Eval eval(const UnitBox& b, const std::array<bool, 4>& want, double bound) const {
    Eval out;
    const BoxDuals x = duals(b);
    const std::array<double, 3>&mid = x.mid, &rad = x.rad;
    const std::array<D3, 4> nat = branches<D3>(x.s1, x.c1, x.s2, x.c2, x.eta);
    std::array<Ball, 4> centre;
    bool have_centre = false;
    std::array<double, 3> spread{};
    for (std::size_t i = 0; i < 4; ++i) {
      if (!want[i]) continue;
      double up = upper_of(nat[i].v, 1);
      if (up <= bound) continue;
      if (!have_centre) centre = at_point(mid), have_centre = true;
      if (lower_of(centre[i], 1) > bound) {
        out.refuted = true;
        out.value = lower_of(centre[i], 1);
        return out;
      }
      Ball mv = centre[i];
      for (std::size_t d = 0; d < 3; ++d) {
        const Ball term = nat[i].d[d] * zero_pm((d < 2 ? two_pi : eta_span) * Ball(rad[d]));
        mv = mv + term;
        spread[d] = std::max(spread[d], upper_abs_d(term));
      }
      up = std::min(up, upper_of(mv, 1));
      if (up <= bound) continue;
      out.left[i] = true;
      out.upper = std::max(out.upper, up);
    }
    // Split where the mean-value terms spread most; where they are unbounded (a root at 0),
    // the widest side (2π r in α, eta_span r in η̄).
    const bool finite =
        std::isfinite(spread[0]) && std::isfinite(spread[1]) && std::isfinite(spread[2]);
    for (std::size_t d = 0; d < 3; ++d)
      if (!finite) spread[d] = rad[d] * (d < 2 ? 6.3 : upper_of(eta_span, 1));
    for (int d = 1; d < 3; ++d)
      if (spread[static_cast<std::size_t>(d)] > spread[static_cast<std::size_t>(out.widest)])
        out.widest = d;
    return out;
  }

  void confirm(const UnitBox& b, const std::array<bool, 4>& want, double bound, int depth,
               std::size_t max_eval, Confirmation& c) const {
    const Eval e = eval(b, want, bound);
    ++c.evaluations;
    if (e.refuted) {
      c.refuted = true;
      c.confirmed = false;
      for (std::size_t d = 0; d < 3; ++d) c.point[d] = 0.5 * (b.lo[d] + b.hi[d]);
      c.value = e.value;
      return;
    }
    if (!(e.left[0] || e.left[1] || e.left[2] || e.left[3])) return;
    bisect(b, e.widest, e.upper, depth, max_eval, c,
           [&](const UnitBox& half) { confirm(half, e.left, bound, depth - 1, max_eval, c); });
  }
};

Kappa22::Kappa22(const CaseParams& p, int det_sign, double L, const ClassConsts& q)
    : impl_(new Impl) {
  impl_->k = case_consts(p);
  impl_->M3 = Ball(q.u_r3_max);
  impl_->kk = Ball(q.K_diag[0]);
  impl_->k3 = Ball(q.K_diag[2]);
  impl_->inv_k = Ball(1.0) / impl_->kk;
  impl_->inv_k3 = Ball(1.0) / impl_->k3;
  impl_->sign = det_sign > 0 ? 1 : -1;
  impl_->L = L;
  impl_->set_unit_map(p);
}

Kappa22::~Kappa22() = default;

std::array<double, 2> Kappa22::at_unit_point(const std::array<double, 3>& u) const {
  const std::array<Ball, 4> b = impl_->at_point(u);
  double lo = -std::numeric_limits<double>::infinity(), hi = lo;
  for (const Ball& x : b) {
    lo = std::max(lo, lower_of(x, 1));
    hi = std::max(hi, upper_of(x, 1));
  }
  return {lo, hi};
}

Confirmation Kappa22::confirm(const UnitBox& box, double bound, int max_depth,
                              std::size_t max_evaluations) const {
  Confirmation c;
  if (!(bound >= 0) || !std::isfinite(bound)) return c;
  c.confirmed = true;
  c.best = -std::numeric_limits<double>::infinity();
  impl_->confirm(box, {true, true, true, true}, bound, max_depth, max_evaluations, c);
  if (c.refuted) c.confirmed = false;
  return c;
}

double k_norm_upper(const std::array<double, 9>& K) {
  Ball n1, ninf;  // ‖K‖₁ (max column sum), ‖K‖∞ (max row sum), of |entries|
  for (std::size_t i = 0; i < 3; ++i) {
    Ball row, col;
    for (std::size_t j = 0; j < 3; ++j) {
      row = row + abs_upper(Ball(K[3 * i + j]));
      col = col + abs_upper(Ball(K[3 * j + i]));
    }
    if (upper_of(row, 1) > upper_of(ninf, 1)) ninf = row;
    if (upper_of(col, 1) > upper_of(n1, 1)) n1 = col;
  }
  return upper_of(sqrt(n1 * ninf), 1);  // ‖K‖₂ ≤ sqrt(‖K‖₁‖K‖∞)
}

double lambda_min_lower(const std::array<double, 9>& K) {
  double lam = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < 3; ++i) {
    // Gershgorin on S = (K + Kᵀ)/2: λ_min ≥ min_i (S_ii − Σ_{j≠i} |S_ij|).
    Ball g = Ball(K[4 * i]);
    for (std::size_t j = 0; j < 3; ++j)
      if (j != i) g = g - abs_upper((Ball(K[3 * i + j]) + Ball(K[3 * j + i])) / Ball(2.0));
    lam = std::min(lam, lower_of(g, 1));
  }
  return lam;
}

}  // namespace skateproof::checker
