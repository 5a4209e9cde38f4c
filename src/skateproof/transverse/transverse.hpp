#pragma once
/// The transverse functions of Sec. IV.E: f_c (37), Ψ (36), f = Ψ(f_c(α), η̄_r) (35),
/// f_g = (f1, f2, f3), x4* = f4 + η̄_r, and h (39), with analytic partial derivatives.
/// Written once, templated on the scalar T (double, Interval, AD<N, T>).
#include <Eigen/Core>

#include "skateproof/scalar/autodiff.hpp"
#include "skateproof/scalar/matrix.hpp"
#include "skateproof/scalar/interval.hpp"  // sqr for double and Interval
#include "skateproof/scalar/scalars.hpp"

#include "skateproof/lie/se2.hpp"

/// The scalars whose transverse formulas are compiled once, in instantiate.cpp (extern template
/// below and in first_ and second_subsystem.hpp): the interval and autodiff ones of the
/// certifier and the Appendix, the costliest to compile, whose run time interval operations
/// dominate (bench_bounds unchanged). double and AD<1, double>, the controller's and the
/// simulation's, stay inline: as calls, bench_sim's runs took 42% longer.
#define SKATEPROOF_FOR_EACH_OUT_OF_LINE_SCALAR(X) \
  X(::skateproof::ADd3)                           \
  X(::skateproof::Interval)                       \
  X(::skateproof::ADi3)

namespace skateproof::transverse {

/// Parameters of f_c (37): ε1..ε4 and μ ∈ {0, 1}.
template <typename T>
struct FcParams {
  using Scalar = T;
  T eps1, eps2, eps3, eps4, mu;
};

/// The trigonometric values (37) uses: sin and cos of α1 and α2, sin 2α1 and sin 2α2, so that
/// formulas evaluated together (f_c, N(α) of the closed-form det H̄_g) compute them once.
/// sin 2α is not formed as 2 sin α cos α: for intervals that would be a wider enclosure.
template <typename T>
struct FcTrig {
  T s1, c1, s2, c2, s2a1, s2a2;
};

template <typename T>
FcTrig<T> fc_trig(const T& a1, const T& a2) {
  using std::sin;
  const SinCos<T> t1 = sin_cos(a1), t2 = sin_cos(a2);
  return FcTrig<T>{t1.s, t1.c, t2.s, t2.c, sin(lit<T>(2) * a1), sin(lit<T>(2) * a2)};
}

/// Eq. (37), from the trigonometric values of α.
template <typename T>
Vec4<T> f_c(const FcParams<T>& p, const FcTrig<T>& t) {
  Vec4<T> f;
  f(0) = p.eps1 * (t.s1 + p.mu) + p.eps3 * (t.s2 + p.mu);
  f(1) = p.eps2 * t.c1;
  f(2) = p.eps1 * p.eps2 / lit<T>(4) * t.s2a1 - p.eps4 * t.c2;
  f(3) = p.eps1 * p.eps1 * p.eps2 / lit<T>(6) * sqr(t.s1) * t.c1 -
         p.eps3 * p.eps4 / lit<T>(4) * t.s2a2 - p.eps1 * p.eps4 * t.s1 * t.c2;
  return f;
}

/// Eq. (37).
template <typename T>
Vec4<T> f_c(const FcParams<T>& p, const T& a1, const T& a2) {
  return f_c(p, fc_trig(a1, a2));
}

/// ∂f_c/∂α of (37), by hand; checked against autodiff in tests/transverse.
/// From the trigonometric values of α and c2a_i = cos 2α_i.
template <typename T>
Mat42<T> df_c_dalpha(const FcParams<T>& p, const FcTrig<T>& t, const T& c2a1, const T& c2a2) {
  const T &s1 = t.s1, &c1 = t.c1, &s2 = t.s2, &c2 = t.c2;
  Mat42<T> d;
  d(0, 0) = p.eps1 * c1;
  d(0, 1) = p.eps3 * c2;
  d(1, 0) = -p.eps2 * s1;
  d(1, 1) = lit<T>(0);
  d(2, 0) = p.eps1 * p.eps2 / lit<T>(2) * c2a1;
  d(2, 1) = p.eps4 * s2;
  d(3, 0) = p.eps1 * p.eps1 * p.eps2 / lit<T>(6) * (lit<T>(2) * s1 * c1 * c1 - s1 * s1 * s1) -
            p.eps1 * p.eps4 * c1 * c2;
  d(3, 1) = -p.eps3 * p.eps4 / lit<T>(2) * c2a2 + p.eps1 * p.eps4 * s1 * s2;
  return d;
}
/// FcTrig and cos 2α_i: every trigonometric value of α that (35)–(37) and their derivatives
/// use, computed once for formulas evaluated together.
template <typename T>
struct AlphaTrig {
  FcTrig<T> t;
  T c2a1, c2a2;
};
/// The values of fc_trig(a1, a2) and cos 2α_i, with each angle's sin and cos formed together.
template <typename T>
AlphaTrig<T> alpha_trig(const T& a1, const T& a2) {
  const SinCos<T> t1 = sin_cos(a1), t2 = sin_cos(a2);
  const SinCos<T> d1 = sin_cos(T(lit<T>(2) * a1)), d2 = sin_cos(T(lit<T>(2) * a2));
  return AlphaTrig<T>{FcTrig<T>{t1.s, t1.c, t2.s, t2.c, d1.s, d2.s}, d1.c, d2.c};
}
template <typename T>
Mat42<T> df_c_dalpha(const FcParams<T>& p, const T& a1, const T& a2) {
  const AlphaTrig<T> at = alpha_trig(a1, a2);
  return df_c_dalpha(p, at.t, at.c2a1, at.c2a2);
}

/// Eq. (36). OCR reading (rows run together): with w = f_c3 + η̄ f_c1,
/// Ψ = (f_c1, f_c4 + η̄ f_c1²/2, atan(w), (f_c2 + η̄)/(1 + w²)^{3/2} − η̄);
/// confirmed by the transversality tests in tests/certify and tests/transverse.
template <typename T>
Vec4<T> Psi(const Vec4<T>& fc, const T& eta) {
  using std::atan;
  using std::sqrt;
  const T w = fc(2) + eta * fc(0);
  const T d = lit<T>(1) + sqr(w);
  Vec4<T> r;
  r(0) = fc(0);
  r(1) = fc(3) + eta * fc(0) * fc(0) / lit<T>(2);
  r(2) = atan(w);
  r(3) = (fc(1) + eta) / (d * sqrt(d)) - eta;
  return r;
}

/// ∂Ψ/∂f_c of (36), by hand.
template <typename T>
Mat4<T> dPsi_dfc(const Vec4<T>& fc, const T& eta) {
  using std::sqrt;
  const T w = fc(2) + eta * fc(0);
  const T d = lit<T>(1) + sqr(w);
  const T d32 = d * sqrt(d);  // (1 + w²)^{3/2}
  const T d52 = d32 * d;      // (1 + w²)^{5/2}
  const T num = fc(1) + eta;
  Mat4<T> j = Mat4<T>::Constant(lit<T>(0));
  j(0, 0) = lit<T>(1);
  j(1, 0) = eta * fc(0);
  j(1, 3) = lit<T>(1);
  j(2, 0) = eta / d;
  j(2, 2) = lit<T>(1) / d;
  j(3, 0) = -lit<T>(3) * num * w * eta / d52;
  j(3, 1) = lit<T>(1) / d32;
  j(3, 2) = -lit<T>(3) * num * w / d52;
  return j;
}

/// ∂Ψ/∂η̄ of (36), by hand.
template <typename T>
Vec4<T> dPsi_deta(const Vec4<T>& fc, const T& eta) {
  using std::sqrt;
  const T w = fc(2) + eta * fc(0);
  const T d = lit<T>(1) + sqr(w);
  const T d32 = d * sqrt(d);
  const T num = fc(1) + eta;
  Vec4<T> r;
  r(0) = lit<T>(0);
  r(1) = fc(0) * fc(0) / lit<T>(2);
  r(2) = fc(0) / d;
  r(3) = lit<T>(1) / d32 - lit<T>(3) * num * w * fc(0) / (d32 * d) - lit<T>(1);
  return r;
}

/// f_g, x4* and their partial derivatives at (α, η̄_r): everything Sec. IV.B needs of (35).
template <typename T>
struct TransverseValue {
  using Scalar = T;
  Vec3<T> f_g;           // (f1, f2, f3) of (35)
  T x4_star;             // f4 + η̄_r
  Mat32<T> df_g_dalpha;  // ∂f_g/∂α
  Vec3<T> df_g_deta;     // ∂f_g/∂η̄_r  (∂f_g/∂t = ∂f_g/∂η̄_r · η̄̇_r)
  Eigen::Matrix<T, 1, 2> dx4_dalpha;
  T dx4_deta;
};

/// The part of TransverseValue that needs no derivative in α: f_g, x4* and ∂f_g/∂η̄_r of (35),
/// for the suprema that use only these (cheaper than transverse_value(): no ∂Ψ/∂f_c · ∂f_c/∂α).
template <typename T>
struct PsiValue {
  Vec3<T> f_g;
  T x4_star;
  Vec3<T> df_g_deta;
};
template <typename T>
PsiValue<T> psi_value(const FcParams<T>& p, const FcTrig<T>& t, const T& eta) {
  const Vec4<T> fc = f_c(p, t);
  const Vec4<T> f = Psi(fc, eta);
  return PsiValue<T>{f.template head<3>(), T(f(3) + eta), dPsi_deta(fc, eta).template head<3>()};
}

/// Eq. (35): f(α, t) = Ψ(f_c(α), η̄_r(t)), x4* = f4 + η̄_r, with the chain rule for derivatives.
template <typename T>
TransverseValue<T> transverse_value(const FcParams<T>& p, const AlphaTrig<T>& at, const T& eta) {
  const Vec4<T> fc = f_c(p, at.t);
  const Vec4<T> f = Psi(fc, eta);
  const Mat4<T> jp = dPsi_dfc(fc, eta);
  const Mat42<T> dfc_da = df_c_dalpha(p, at.t, at.c2a1, at.c2a2);
  // ∂f/∂α = ∂Ψ/∂f_c · ∂f_c/∂α, summed by hand: Eigen's product starts its sums from
  // Scalar(0), which nested autodiff (second derivatives in the certifier) cannot build.
  Mat42<T> df_da;
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 2; ++k) {
      T acc = jp(i, 0) * dfc_da(0, k);
      for (int j = 1; j < 4; ++j) acc += jp(i, j) * dfc_da(j, k);
      df_da(i, k) = acc;
    }
  const Vec4<T> df_de = dPsi_deta(fc, eta);
  TransverseValue<T> v;
  v.f_g = f.template head<3>();
  v.x4_star = f(3) + eta;
  v.df_g_dalpha = df_da.template topRows<3>();
  v.df_g_deta = df_de.template head<3>();
  v.dx4_dalpha = df_da.row(3);
  v.dx4_deta = df_de(3) + lit<T>(1);
  return v;
}
template <typename T>
TransverseValue<T> transverse_value(const FcParams<T>& p, const T& a1, const T& a2, const T& eta) {
  return transverse_value(p, alpha_trig(a1, a2), eta);
}

/// Parameters of h (39).
template <typename T>
struct HParams {
  using Scalar = T;
  T eps5, eps6;
};

/// Eq. (39): h(β) = (ε5 sin β, (ε5ε6/4) sin 2β, ε6 cos β). (Prop. 4.1 states h: T → R; its
/// codomain is R³, as (30) and (39) require.)
template <typename T>
Vec3<T> h_fn(const HParams<T>& p, const T& beta) {
  using std::cos;
  using std::sin;
  return Vec3<T>(p.eps5 * sin(beta), p.eps5 * p.eps6 / lit<T>(4) * sin(lit<T>(2) * beta),
                 p.eps6 * cos(beta));
}

/// dh/dβ of (39), by hand.
template <typename T>
Vec3<T> dh_dbeta(const HParams<T>& p, const T& beta) {
  using std::cos;
  using std::sin;
  return Vec3<T>(p.eps5 * cos(beta), p.eps5 * p.eps6 / lit<T>(2) * cos(lit<T>(2) * beta),
                 -p.eps6 * sin(beta));
}

/// 3×3 determinant by cofactors: only ring operations, so it is sound for intervals and
/// exact derivatives for autodiff (Eigen's determinant() may pivot, i.e. compare values of T).
template <typename T>
T det3(const Mat3<T>& m) {
  return m(0, 0) * (m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1)) -
         m(0, 1) * (m(1, 0) * m(2, 2) - m(1, 2) * m(2, 0)) +
         m(0, 2) * (m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0));
}

/// (35)–(37), (39) and their derivatives for one scalar T, as `PREFIX template` declarations:
/// explicit instantiation declarations (PREFIX extern) below, so that users do not compile them
/// again, and their definitions for every supported scalar in transverse/instantiate.cpp.
#define SKATEPROOF_TRANSVERSE_FORMULAS(PREFIX, T)                                                 \
  PREFIX template FcTrig<T> fc_trig<T>(const T&, const T&);                                       \
  PREFIX template Vec4<T> f_c<T>(const FcParams<T>&, const FcTrig<T>&);                           \
  PREFIX template Vec4<T> f_c<T>(const FcParams<T>&, const T&, const T&);                         \
  PREFIX template Mat42<T> df_c_dalpha<T>(const FcParams<T>&, const FcTrig<T>&, const T&,         \
                                          const T&);                                              \
  PREFIX template AlphaTrig<T> alpha_trig<T>(const T&, const T&);                                 \
  PREFIX template Mat42<T> df_c_dalpha<T>(const FcParams<T>&, const T&, const T&);                \
  PREFIX template Vec4<T> Psi<T>(const Vec4<T>&, const T&);                                       \
  PREFIX template Mat4<T> dPsi_dfc<T>(const Vec4<T>&, const T&);                                  \
  PREFIX template Vec4<T> dPsi_deta<T>(const Vec4<T>&, const T&);                                 \
  PREFIX template PsiValue<T> psi_value<T>(const FcParams<T>&, const FcTrig<T>&, const T&);       \
  PREFIX template TransverseValue<T> transverse_value<T>(const FcParams<T>&, const AlphaTrig<T>&, \
                                                         const T&);                               \
  PREFIX template TransverseValue<T> transverse_value<T>(const FcParams<T>&, const T&, const T&,  \
                                                         const T&);                               \
  PREFIX template Vec3<T> h_fn<T>(const HParams<T>&, const T&);                                   \
  PREFIX template Vec3<T> dh_dbeta<T>(const HParams<T>&, const T&);                               \
  PREFIX template T det3<T>(const Mat3<T>&);

#define SKATEPROOF_X(T) SKATEPROOF_TRANSVERSE_FORMULAS(extern, T)
SKATEPROOF_FOR_EACH_OUT_OF_LINE_SCALAR(SKATEPROOF_X)
#undef SKATEPROOF_X

}  // namespace skateproof::transverse
