#pragma once
/// The pointwise expressions of the sharp Appendix bounds (proofs/appendix-bounds.md §4–7),
/// written once on the scalar: double (tests, closed-loop checks), Interval and autodiff over
/// Interval (the branch and bound of appendix/suprema.cpp, whose suprema over (α, η̄) and the
/// cases (μ, sign) are the constants of the bounds).
#include <array>

#include "skateproof/scalar/autodiff.hpp"
#include "skateproof/scalar/interval.hpp"
#include "skateproof/scalar/scalars.hpp"
#include "skateproof/transverse/first_subsystem.hpp"

namespace skateproof::appendix {

/// sqrt(x + δ) ≥ sqrt(x) for x ≥ 0: the branch and bound's upper searches use δ > 0, which
/// keeps the derivative finite (≤ |x'|/(2√δ)) on boxes whose enclosure of x reaches 0 and
/// loosens the bound by at most √δ; values at points (the attained lower bounds) use δ = 0.
template <typename T>
T root(const T& x, double delta) {
  using std::sqrt;
  const T y = x + lit<T>(delta);
  return sqrt(y);
}

/// H̄_g⁻¹ at (α, η̄) = N(α)H̄_g⁻¹ / N(α), the closed form of transverse/first_subsystem.hpp
/// (cofactors whose η̄² terms cancel, over the Coq-proven closed-form det), so the interval
/// enclosure has neither the cancellation of a 3×3 adjugate nor a division by an enclosure of
/// det H̄_g. `sign` is the certified sign of N on the case, `floor` ≤ |N| (the certified L of
/// the case works: |N| ≥ L(1+w²)^{3/2} ≥ L).
template <typename T>
Mat3<T> hg_inverse(const transverse::FcParams<T>& p, const transverse::AlphaTrig<T>& at,
                   const T& eta, double sign, double floor) {
  const T abs_n = floor_at(T(lit<T>(sign) * det_H_g_bar_numerator(p, at.t)), floor);
  const T inv_n = lit<T>(sign) / abs_n;
  Mat3<T> m = H_g_bar_inverse_times_N(p, at, eta);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = m(i, j) * inv_n;
  return m;
}

/// H̄_g⁻¹ and the transverse values the bounds use (f_g, x4*, ∂f_g/∂η̄) at (α, η̄).
template <typename T>
struct HgPoint {
  using Scalar = T;
  transverse::PsiValue<T> tv;
  Mat3<T> inv;  // H̄_g⁻¹
};

template <typename T>
HgPoint<T> hg_point(const transverse::FcParams<T>& p, const transverse::AlphaTrig<T>& at,
                    const T& eta, double sign, double floor) {
  return HgPoint<T>{psi_value(p, at.t, eta), hg_inverse(p, at, eta, sign, floor)};
}
template <typename T>
HgPoint<T> hg_point(const transverse::FcParams<T>& p, const T& a1, const T& a2, const T& eta,
                    double sign, double floor) {
  return hg_point(p, transverse::alpha_trig(a1, a2), eta, sign, floor);
}
template <typename T>
Mat3<T> hg_inverse(const transverse::FcParams<T>& p, const T& a1, const T& a2, const T& eta,
                   double sign, double floor) {
  return hg_inverse(p, alpha_trig(a1, a2), eta, sign, floor);
}

/// yᵀ W y for symmetric W (entries as T), by the upper triangle (one product per pair).
template <typename T>
T quad_form(const Mat3<T>& W, const Vec3<T>& y) {
  T q = W(0, 0) * sqr(y(0)) + W(1, 1) * sqr(y(1)) + W(2, 2) * sqr(y(2));
  return q + lit<T>(2) * (W(0, 1) * y(0) * y(1) + W(0, 2) * y(0) * y(2) + W(1, 2) * y(1) * y(2));
}

/// M v and Mᵀ v summed by hand: Eigen's products start from Scalar(0), which nested autodiff
/// (the engine's second-order form) cannot build.
template <typename T>
Vec3<T> mat_vec(const Mat3<T>& m, const Vec3<T>& v) {
  Vec3<T> r;
  for (int i = 0; i < 3; ++i) r(i) = m(i, 0) * v(0) + m(i, 1) * v(1) + m(i, 2) * v(2);
  return r;
}
template <typename T>
Vec3<T> mat_t_vec(const Mat3<T>& m, const Vec3<T>& v) {
  Vec3<T> r;
  for (int i = 0; i < 3; ++i) r(i) = m(0, i) * v(0) + m(1, i) * v(1) + m(2, i) * v(2);
  return r;
}

template <typename T>
T norm_sq(const Vec3<T>& v) {
  return sqr(v(0)) + sqr(v(1)) + sqr(v(2));
}

/// §4: κ(α, η̄) = (|a||b| + |aᵀb|)/2 for controller (24), a = W_g^{-1/2} e1,
/// b = W_g^{1/2} H̄_g⁻¹ e3, so |a|² = (W_g⁻¹)₁₁, |b|² = c3ᵀ W_g c3, aᵀb = c3_1 (c3 = H̄_g⁻¹e3).
/// Returned as the two smooth branches (|a||b| ± aᵀb)/2; κ is the larger. δ: see root().
template <typename T>
std::array<T, 2> kappa24_branches(const Mat3<T>& inv, const Mat3<T>& W, const T& w11_inv,
                                  double delta = 0) {
  const Vec3<T> c3 = inv.col(2);
  const T ab = root(T(w11_inv * quad_form(W, c3)), delta);
  return {(ab + c3(0)) / lit<T>(2), (ab - c3(0)) / lit<T>(2)};
}

/// |b| = |W_g^{1/2} H̄_g⁻¹ e3| (§6, [B]).
template <typename T>
T b_norm(const Mat3<T>& inv, const Mat3<T>& W, double delta = 0) {
  return root(quad_form(W, Vec3<T>(inv.col(2))), delta);
}

// The functions below that take `const TV& tv` use its f_g, x4_star and df_g_deta only: a
// transverse::TransverseValue or the cheaper transverse::PsiValue (transverse.hpp).

/// |A_g H̄_g e1|² = |(c f3 + f2 x4*, s f3 − f1 x4*, x4*)|² (§6, T5: σ1).
template <typename T, template <typename> class TV>
T sigma1_sq(const TV<T>& tv) {
  return norm_sq(mat_vec(transverse::A_g(tv.f_g), transverse::H_g_e1(tv.x4_star, tv.f_g)));
}

/// Class constants of the lower-order terms (proofs/appendix-bounds.md §6), as enclosures.
struct ClassConstants {
  Interval M, M3, eta_dot, K_norm;
};

/// ‖A_g‖₂ = ‖A_g⁻¹‖₂ = (|f_12| + sqrt(|f_12|² + 4))/2 ((17): A_g = I + n e3ᵀ, n ⊥ e3).
template <typename T, template <typename> class TV>
T A_g_norm(const TV<T>& tv, double delta = 0) {
  using std::sqrt;
  const T f12sq = sqr(tv.f_g(0)) + sqr(tv.f_g(1));
  return (root(f12sq, delta) + sqrt(f12sq + lit<T>(4))) / lit<T>(2);
}

/// The feed-forward size at the point: |∂f_g/∂η̄| η̇ + M + M3 |f_12| ≥ |∂_t f_g| + |p_g's
/// z-free part|.
template <typename T, template <typename> class TV>
T feed_forward(const TV<T>& tv, const ClassConstants& k, double delta = 0) {
  return root(norm_sq(tv.df_g_deta), delta) * lit<T>(k.eta_dot) + lit<T>(k.M) +
         lit<T>(k.M3) * root(T(sqr(tv.f_g(0)) + sqr(tv.f_g(1))), delta);
}

/// §6 [B]: β1(α, η̄) = |b| |e1ᵀH̄⁻¹| (‖A_g⁻¹‖ ‖K_g‖ + M3) ≥ |b| (|e1ᵀH̄⁻¹A_g⁻¹| ‖K_g‖ +
/// |e1ᵀH̄⁻¹| M3).
template <typename T>
T beta1(const HgPoint<T>& q, const Mat3<T>& W, const ClassConstants& k, double delta = 0) {
  const Vec3<T> r1 = q.inv.row(0).transpose();
  return b_norm(q.inv, W, delta) * root(norm_sq(r1), delta) *
         (A_g_norm(q.tv, delta) * lit<T>(k.K_norm) + lit<T>(k.M3));
}

/// §6 [B]: β0(α, η̄) = |b| |e1ᵀH̄⁻¹| (|∂f_g/∂η̄| η̇ + M + M3 |f_12|).
template <typename T>
T beta0(const HgPoint<T>& q, const Mat3<T>& W, const ClassConstants& k, double delta = 0) {
  const Vec3<T> r1 = q.inv.row(0).transpose();
  return b_norm(q.inv, W, delta) * root(norm_sq(r1), delta) * feed_forward(q.tv, k, delta);
}

/// §6: |q_0| ≤ ‖A_g‖ (|∂f_g/∂η̄| η̇ + M + M3 |f_12|).
template <typename T, template <typename> class TV>
T q0_bound(const TV<T>& tv, const ClassConstants& k, double delta = 0) {
  return A_g_norm(tv, delta) * feed_forward(tv, k, delta);
}

/// A_g⁻¹ = 2I − A_g (A_g = I + N with N² = 0, (17)).
template <typename T>
Mat3<T> A_g_inverse(const Vec3<T>& f_g) {
  Mat3<T> a = identity3<T>();
  a(0, 2) = -f_g(1);
  a(1, 2) = f_g(0);
  return a;
}

/// §7, controller (22) with K_g = diag(k, k, k3): the four branches
/// (|K^{-1/2}c||K^{-1/2}d| ± cᵀK⁻¹d)/2 for u_r3 = ±M3, c = (K_g A_g⁻ᵀ + u_r3 Ĵᵀ) H̄_g⁻ᵀ e1,
/// d = A_g e3, Ĵ = diag(J, 0), J(x, y) = (y, −x).
template <typename T>
std::array<T, 4> kappa22_branches(const HgPoint<T>& q, const Vec3<T>& k_diag, const T& M3,
                                  double delta = 0) {
  const Vec3<T> r1 = q.inv.row(0).transpose();
  const Vec3<T> d(q.tv.f_g(1), -q.tv.f_g(0), lit<T>(1));
  const Vec3<T> kr = mat_t_vec(A_g_inverse(q.tv.f_g), r1);  // A_g⁻ᵀ H̄⁻ᵀ e1
  std::array<T, 4> out;
  for (int s = 0; s < 2; ++s) {
    const T u = s == 0 ? M3 : T(-M3);
    // Ĵᵀ r1 = (−r1_2, r1_1, 0).
    const Vec3<T> c(k_diag(0) * kr(0) - u * r1(1), k_diag(1) * kr(1) + u * r1(0),
                    k_diag(2) * kr(2));
    T cc = sqr(c(0)) / k_diag(0), dd = sqr(d(0)) / k_diag(0), cd = c(0) * d(0) / k_diag(0);
    for (int i = 1; i < 3; ++i) {
      cc += sqr(c(i)) / k_diag(i);
      dd += sqr(d(i)) / k_diag(i);
      cd += c(i) * d(i) / k_diag(i);
    }
    const T prod = root(T(cc * dd), delta);
    out[std::size_t(2 * s)] = (prod + cd) / lit<T>(2);
    out[std::size_t(2 * s + 1)] = (prod - cd) / lit<T>(2);
  }
  return out;
}

/// §7: |e1ᵀH̄⁻¹| |A_g e3| (|∂f_g/∂η̄| η̇ + M + M3 |f_12|), the |z|-linear coefficient of (22).
template <typename T>
T rho22(const HgPoint<T>& q, const ClassConstants& k, double delta = 0) {
  using std::sqrt;
  const Vec3<T> r1 = q.inv.row(0).transpose();
  const T ae3 = sqrt(lit<T>(1) + sqr(q.tv.f_g(0)) + sqr(q.tv.f_g(1)));
  return root(norm_sq(r1), delta) * ae3 * feed_forward(q.tv, k, delta);
}

}  // namespace skateproof::appendix
