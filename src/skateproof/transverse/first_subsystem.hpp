#pragma once
/// Sec. IV.B, control of the first subsystem (11): pose error g̃, p_g (14), z_g (15), A_g (17),
/// H_g and H̄_g (18)–(19), B_g and q_g (21). Templated on the scalar.
#include <array>

#include "skateproof/lie/se2.hpp"
#include "skateproof/transverse/transverse.hpp"

namespace skateproof::transverse {

/// g̃ = g_r⁻¹ • g (after (12)).
template <typename T>
Vec3<T> pose_error(const Vec3<T>& g_r, const Vec3<T>& g) {
  return lie::se2_between(g_r, g);  // = lie::se2_compose(lie::se2_inverse(g_r), g)
}

/// Eq. (14): p_g(g̃, t) = −u_r + (g̃2 u_r3, −g̃1 u_r3, 0).
template <typename T>
Vec3<T> p_g(const Vec3<T>& g_tilde, const Vec3<T>& u_r) {
  return Vec3<T>(-u_r(0) + g_tilde(1) * u_r(2), -u_r(1) - g_tilde(0) * u_r(2), -u_r(2));
}

/// Eq. (15): z_g = g̃ • f_g⁻¹.
template <typename T>
Vec3<T> z_g(const Vec3<T>& g_tilde, const Vec3<T>& f_g) {
  return lie::se2_compose(g_tilde, lie::se2_inverse(f_g));
}

/// Eq. (17).
template <typename T>
Mat3<T> A_g(const Vec3<T>& f_g) {
  Mat3<T> a = identity3<T>();
  a(0, 2) = f_g(1);
  a(1, 2) = -f_g(0);
  return a;
}

/// The first column of H_g (16): (cos f3, sin f3, x4).
template <typename T>
Vec3<T> H_g_e1(const T& x4, const Vec3<T>& f_g) {
  const SinCos<T> t = sin_cos(f_g(2));
  return Vec3<T>(t.c, t.s, x4);
}

/// Eq. (18), rebuilt from (13) and (15) because the OCR garbles it: column 1 is
/// (cos f_g3, sin f_g3, x4), columns 2–3 are −∂f_g/∂α (row i holds −∂f_gi/∂α; the OCR shows
/// rows 1 and 2 swapped). Confirmed by differentiating z_g along random motions
/// (tests/transverse/first_subsystem_test.cpp, "(16)").
template <typename T>
Mat3<T> H_g(const T& x4, const Vec3<T>& f_g, const Mat32<T>& df_g_dalpha) {
  Mat3<T> h;
  h.col(0) = H_g_e1(x4, f_g);
  h.template rightCols<2>() = -df_g_dalpha;
  return h;
}

/// Eq. (19): H̄_g(α, t) = H_g(x4*(α, t), α, t).
template <typename T>
Mat3<T> H_g_bar(const TransverseValue<T>& tv) {
  return H_g(tv.x4_star, tv.f_g, tv.df_g_dalpha);
}

/// det H̄_g(α, η̄_r): the quantity hypothesis 1 of Prop. 4.1 bounds away from zero.
template <typename T>
T det_H_g_bar(const FcParams<T>& p, const T& a1, const T& a2, const T& eta) {
  return det3(H_g_bar(transverse_value(p, a1, a2, eta)));
}

/// Numerator of the closed form of det H̄_g (below): it depends on α only, not on η̄_r or μ.
/// N(α) = ε1ε2ε3ε4/4 + (ε1²ε2ε4/3) s1 s2 − (ε1²ε2²ε3/12) c1 s1 c2, s_i = sin α_i, c_i = cos α_i.
template <typename T>
T det_H_g_bar_numerator(const FcParams<T>& p, const FcTrig<T>& t) {
  return p.eps1 * p.eps2 * p.eps3 * p.eps4 / lit<T>(4) +
         p.eps1 * p.eps1 * p.eps2 * p.eps4 / lit<T>(3) * t.s1 * t.s2 -
         p.eps1 * p.eps1 * p.eps2 * p.eps2 * p.eps3 / lit<T>(12) * t.c1 * t.s1 * t.c2;
}
template <typename T>
T det_H_g_bar_numerator(const FcParams<T>& p, const T& a1, const T& a2) {
  return det_H_g_bar_numerator(p, fc_trig(a1, a2));
}

/// Closed form det H̄_g(α, η̄_r) = N(α) / (1 + w²)^{3/2}, w = f_c3 + η̄_r f_c1, of (19) with
/// (35)–(37). Found while writing the Coq development and proven there from the paper's
/// definitions (proofs/coq/paper-section5/Skateproof.v); tested against det_H_g_bar at random
/// points (tests/transverse). So the sign of det H̄_g is the sign of N(α): it does not depend
/// on η̄_r or μ, as Sec. IV.E says of the rank of H_g. The certifier bounds this form, whose
/// interval enclosures lack the heavy cancellation of the 3×3 determinant; the independent
/// checker and Coq re-verify the bounds against the determinant itself.
template <typename T>
T det_H_g_bar_closed(const FcParams<T>& p, const T& a1, const T& a2, const T& eta) {
  using std::sqrt;
  const FcTrig<T> t = fc_trig(a1, a2);
  const Vec4<T> fc = f_c(p, t);
  const T w = fc(2) + eta * fc(0);
  const T d = lit<T>(1) + sqr(w);  // sqr: an interval square is ≥ 0, so d ≥ 1: never a divisor
                                   // touching 0 (the loose division of interval.hpp)
  return det_H_g_bar_numerator(p, t) / (d * sqrt(d));
}

/// det H̄_g(α, ·) at the two ends of an η̄_r range [η_lo, η_hi], from the closed form above,
/// with f_c and N(α) computed once. For fixed α, w = f_c3 + η̄_r f_c1 is affine in η̄_r, so
/// |w| and (1 + w²)^{3/2} are convex in η̄_r and largest at an end: where s·N(α) > 0,
///   min_{η̄ ∈ [η_lo, η_hi]} s·det H̄_g(α, η̄) = min(s·det H̄_g(α, η_lo), s·det H̄_g(α, η_hi)).
/// The certifier therefore searches over α only.
///
/// Scaling (homogeneity): with λ, κ > 0 and ε̃ = (ε1/λ, ε2/κ, ε3/λ, ε4/(λκ)) (the same
/// x = ε3/ε1 and z = ε4/(ε1ε2) as the region theorem), N(α) = λ³κ² Ñ(α) and
/// w(α, η̄) = λκ w̃(α, η̄/κ), so
///   det H̄_g(ε; α, η̄) = κ⁻¹ Ñ(α) / (ν + w̃(α, η̄/κ)²)^{3/2},  ν = (λκ)⁻².
/// `nu` is that ν (1 for the unscaled form): for λ, κ powers of two every rounded operation
/// scales exactly, and sets whose N or w² over- or underflow binary64 stay in range.
/// Divisors are ≥ ν > 0: never the loose division of interval.hpp.
template <typename T>
std::array<T, 2> det_H_g_bar_closed_ends(const FcParams<T>& p, const T& a1, const T& a2,
                                         const T& eta_lo, const T& eta_hi,
                                         const T& nu = lit<T>(1)) {
  using std::sqrt;
  const FcTrig<T> t = fc_trig(a1, a2);
  const Vec4<T> fc = f_c(p, t);
  const T n = det_H_g_bar_numerator(p, t);
  const T d_lo = nu + sqr(T(fc(2) + eta_lo * fc(0)));
  const T d_hi = nu + sqr(T(fc(2) + eta_hi * fc(0)));
  return {n / (d_lo * sqrt(d_lo)), n / (d_hi * sqrt(d_hi))};
}

/// N(α) · H̄_g⁻¹(α, η̄_r) in closed form, from the cofactors of (19) with (35)–(37) and
/// det H̄_g = N(α)/d^{3/2} above, d = 1 + w², w = f_c3 + η̄_r f_c1. With a = ∂f_c1/∂α,
/// g = ∂f_c3/∂α, b = ∂f_c4/∂α (rows of ∂f_c/∂α) and x4* = (f_c2 + η̄_r)/d^{3/2}, the η̄_r²
/// terms of every cofactor cancel, so each entry is affine in η̄_r times a power of √d:
///   row 1: ((P + η̄_r(f_c1 G − A))√d, −G√d, A d^{3/2}),
///   row 2: (f_c3 g2 − f_c2 b2 + η̄_r(f_c3 a2 + f_c1 g2 − f_c1 f_c2 a2 − b2), a2 f_c2 − g2, B d),
///   row 3: (f_c2 b1 − f_c3 g1 + η̄_r(f_c1 f_c2 a1 + b1 − f_c3 a1 − f_c1 g1), g1 − a1 f_c2, C d),
/// A = a1 b2 − a2 b1, B = b2 − a2 f_c3, C = a1 f_c3 − b1, G = a1 g2 − a2 g1, P = b1 g2 − b2 g1.
/// Checked against the inverse of H_g_bar at random points (tests/transverse). Interval
/// enclosures of it avoid both the 3×3 cancellation and the division by det H̄_g's enclosure.
template <typename T>
Mat3<T> H_g_bar_inverse_times_N(const FcParams<T>& p, const AlphaTrig<T>& at, const T& eta) {
  using std::sqrt;
  const Vec4<T> fc = f_c(p, at.t);
  const Mat42<T> j = df_c_dalpha(p, at.t, at.c2a1, at.c2a2);
  const T &F1 = fc(0), &f2 = fc(1), &f3 = fc(2);
  const T &ea1 = j(0, 0), &ea2 = j(0, 1), &g1 = j(2, 0), &g2 = j(2, 1), &b1 = j(3, 0),
          &b2 = j(3, 1);
  const T w = f3 + eta * F1;
  const T d = lit<T>(1) + sqr(w);
  const T sd = sqrt(d);
  const T A = ea1 * b2 - ea2 * b1, B = b2 - ea2 * f3, C = ea1 * f3 - b1;
  const T G = ea1 * g2 - ea2 * g1, P = b1 * g2 - b2 * g1;
  Mat3<T> m;
  m(0, 0) = (P + eta * (F1 * G - A)) * sd;
  m(0, 1) = -G * sd;
  m(0, 2) = A * d * sd;
  m(1, 0) = f3 * g2 - f2 * b2 + eta * (f3 * ea2 + F1 * g2 - F1 * f2 * ea2 - b2);
  m(1, 1) = ea2 * f2 - g2;
  m(1, 2) = B * d;
  m(2, 0) = f2 * b1 - f3 * g1 + eta * (F1 * f2 * ea1 + b1 - f3 * ea1 - F1 * g1);
  m(2, 1) = g1 - ea1 * f2;
  m(2, 2) = C * d;
  return m;
}
template <typename T>
Mat3<T> H_g_bar_inverse_times_N(const FcParams<T>& p, const T& a1, const T& a2, const T& eta) {
  return H_g_bar_inverse_times_N(p, alpha_trig(a1, a2), eta);
}

/// R̄(z_g3) A_g, the left factor of both B_g and q_g in (21): a caller that needs both (the
/// controller, in every evaluation) forms it once, which gives bitwise the same B_g and q_g.
template <typename T>
Mat3<T> RA_g(const Vec3<T>& zg, const Vec3<T>& f_g) {
  return lie::rot_bar(zg(2)) * A_g(f_g);
}

/// Eq. (21): B_g = R̄(z_g3) A_g H̄_g, from ra = RA_g(z_g, f_g).
template <typename T>
Mat3<T> B_g(const Mat3<T>& ra, const TransverseValue<T>& tv) {
  return ra * H_g_bar(tv);
}
/// Eq. (21): B_g = R̄(z_g3) A_g H̄_g.
template <typename T>
Mat3<T> B_g(const Vec3<T>& zg, const TransverseValue<T>& tv) {
  return B_g(RA_g(zg, tv.f_g), tv);
}

/// Eq. (21): q_g = R̄(z_g3) A_g (−∂f_g/∂t + R̄(−z_g3) p_g), with ∂f_g/∂t = ∂f_g/∂η̄_r · η̄̇_r,
/// from ra = RA_g(z_g, f_g).
template <typename T>
Vec3<T> q_g(const Mat3<T>& ra, const Vec3<T>& zg, const TransverseValue<T>& tv, const T& eta_dot,
            const Vec3<T>& pg) {
  const Vec3<T> df_dt = tv.df_g_deta * eta_dot;
  return ra * (-df_dt + lie::rot_bar(T(-zg(2))) * pg);
}
/// Eq. (21): q_g = R̄(z_g3) A_g (−∂f_g/∂t + R̄(−z_g3) p_g), with ∂f_g/∂t = ∂f_g/∂η̄_r · η̄̇_r.
template <typename T>
Vec3<T> q_g(const Vec3<T>& zg, const TransverseValue<T>& tv, const T& eta_dot, const Vec3<T>& pg) {
  return q_g(RA_g(zg, tv.f_g), zg, tv, eta_dot, pg);
}

/// (14)–(21) for one scalar T, as `PREFIX template` declarations: explicit instantiation
/// declarations (PREFIX extern) below for the out-of-line scalars, so that users do not compile
/// them again, and definitions for every supported scalar in transverse/instantiate.cpp.
#define SKATEPROOF_FIRST_SUBSYSTEM_FORMULAS(PREFIX, T)                                        \
  PREFIX template Vec3<T> pose_error<T>(const Vec3<T>&, const Vec3<T>&);                      \
  PREFIX template Vec3<T> p_g<T>(const Vec3<T>&, const Vec3<T>&);                             \
  PREFIX template Vec3<T> z_g<T>(const Vec3<T>&, const Vec3<T>&);                             \
  PREFIX template Mat3<T> A_g<T>(const Vec3<T>&);                                             \
  PREFIX template Vec3<T> H_g_e1<T>(const T&, const Vec3<T>&);                                \
  PREFIX template Mat3<T> H_g<T>(const T&, const Vec3<T>&, const Mat32<T>&);                  \
  PREFIX template Mat3<T> H_g_bar<T>(const TransverseValue<T>&);                              \
  PREFIX template T det_H_g_bar<T>(const FcParams<T>&, const T&, const T&, const T&);         \
  PREFIX template T det_H_g_bar_numerator<T>(const FcParams<T>&, const FcTrig<T>&);           \
  PREFIX template T det_H_g_bar_numerator<T>(const FcParams<T>&, const T&, const T&);         \
  PREFIX template T det_H_g_bar_closed<T>(const FcParams<T>&, const T&, const T&, const T&);  \
  PREFIX template std::array<T, 2> det_H_g_bar_closed_ends<T>(                                \
      const FcParams<T>&, const T&, const T&, const T&, const T&, const T&);                  \
  PREFIX template Mat3<T> H_g_bar_inverse_times_N<T>(const FcParams<T>&, const AlphaTrig<T>&, \
                                                     const T&);                               \
  PREFIX template Mat3<T> H_g_bar_inverse_times_N<T>(const FcParams<T>&, const T&, const T&,  \
                                                     const T&);                               \
  PREFIX template Mat3<T> RA_g<T>(const Vec3<T>&, const Vec3<T>&);                            \
  PREFIX template Mat3<T> B_g<T>(const Mat3<T>&, const TransverseValue<T>&);                  \
  PREFIX template Mat3<T> B_g<T>(const Vec3<T>&, const TransverseValue<T>&);                  \
  PREFIX template Vec3<T> q_g<T>(const Mat3<T>&, const Vec3<T>&, const TransverseValue<T>&,   \
                                 const T&, const Vec3<T>&);                                   \
  PREFIX template Vec3<T> q_g<T>(const Vec3<T>&, const TransverseValue<T>&, const T&,         \
                                 const Vec3<T>&);

#define SKATEPROOF_X(T) SKATEPROOF_FIRST_SUBSYSTEM_FORMULAS(extern, T)
SKATEPROOF_FOR_EACH_OUT_OF_LINE_SCALAR(SKATEPROOF_X)
#undef SKATEPROOF_X

}  // namespace skateproof::transverse
