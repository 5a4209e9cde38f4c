#pragma once
/// The checker's second rigorous arithmetic: CGAL's interval type with hardware directed
/// rounding (CGAL::Interval_nt, the one CGAL's filtered predicates use), for the hot
/// polynomial and rational parts of the 3-D norm claims. It is not the certifier's Boost
/// interval type. The transcendental inputs (sin, cos of a box or of a point) come from Arb
/// (ball.hpp) and are converted outward (to_iv), so every value encloses the exact one.
///
/// `Iv` is the unprotected form: its operations are correct only while the FPU rounds
/// upward, so every Iv operation runs inside an `IvRounding` scope (CGAL's
/// Protect_FPU_rounding, which sets the mode and restores it on exit). No Arb call runs in
/// such a scope (Arb's own double arithmetic assumes round-to-nearest).
///
/// An Iv whose end is NaN is read as unbounded (up, lo below): it is never a confirmation.
#include <CGAL/Interval_nt.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include "skateproof/checker/ball.hpp"

namespace skateproof::checker {

using Iv = CGAL::Interval_nt<false>;
using IvRounding = CGAL::Protect_FPU_rounding<true>;

/// The outward double enclosure of a ball (the whole line when the ball is not finite).
/// Arb only: call it outside an IvRounding scope.
inline Iv to_iv(const Ball& x) {
  if (!arb_is_finite(x.get())) return Iv::largest();
  arf_t lo, hi;
  arf_init(lo);
  arf_init(hi);
  arb_get_lbound_arf(lo, x.get(), kPrec);
  arb_get_ubound_arf(hi, x.get(), kPrec);
  const Iv r(arf_get_d(lo, ARF_RND_FLOOR), arf_get_d(hi, ARF_RND_CEIL));
  arf_clear(lo);
  arf_clear(hi);
  return r;
}

/// Upper end of x (+∞ when an end is NaN), lower end (−∞ then), upper end of |x|.
inline double up(const Iv& x) {
  const double s = x.sup();
  return std::isnan(s) || std::isnan(x.inf()) ? std::numeric_limits<double>::infinity() : s;
}
inline double lo(const Iv& x) { return -up(-x); }
inline double abs_up(const Iv& x) { return std::max(up(x), up(-x)); }

/// a², never below 0 (CGAL's square).
inline Iv sqr(const Iv& a) { return CGAL::square(a); }
/// √(a ∩ [0, ∞)) (CGAL's sqrt takes a negative lower end as 0).
inline Iv nn_sqrt(const Iv& a) { return CGAL::sqrt(a); }
/// a ∩ [1, ∞), for a quantity known to be ≥ 1 (exact: no rounding).
inline Iv at_least_one(const Iv& a) { return {std::max(a.inf(), 1.0), std::max(a.sup(), 1.0)}; }
/// x^(−3/2) for x ≥ 1 (d = 1 + w²): 1/(x √x).
inline Iv rpow32(const Iv& x) { return Iv(1.0) / (x * CGAL::sqrt(x)); }
/// [−r, r] with r the upper end of |s · rad| (the mean-value form's step in one direction).
inline Iv zero_pm(const Iv& s, double rad) {
  const double r = abs_up(s * Iv(rad));
  return {-r, r};
}

/// First-order duals over Iv, the same rules and the same sparsity mask as DualN (ball.hpp):
/// a derivative whose bit of nz is clear is exactly 0 and never computed.
template <std::size_t n>
struct IvDualN {
  Iv v{0.0};
  std::array<Iv, n> d = zeros();
  unsigned nz = (1u << n) - 1;
  bool has(std::size_t i) const { return ((nz >> i) & 1u) != 0; }
  static std::array<Iv, n> zeros() {
    std::array<Iv, n> z;
    z.fill(Iv(0.0));
    return z;
  }
};

template <std::size_t n>
IvDualN<n> operator+(const IvDualN<n>& a, const IvDualN<n>& b) {
  IvDualN<n> r{a.v + b.v, a.d, a.nz | b.nz};
  for (std::size_t i = 0; i < n; ++i)
    if (b.has(i)) r.d[i] = a.has(i) ? a.d[i] + b.d[i] : b.d[i];
  return r;
}
template <std::size_t n>
IvDualN<n> operator-(const IvDualN<n>& a) {
  IvDualN<n> r{-a.v, a.d, a.nz};
  for (std::size_t i = 0; i < n; ++i)
    if (a.has(i)) r.d[i] = -a.d[i];
  return r;
}
template <std::size_t n>
IvDualN<n> operator-(const IvDualN<n>& a, const IvDualN<n>& b) {
  IvDualN<n> r{a.v - b.v, a.d, a.nz | b.nz};
  for (std::size_t i = 0; i < n; ++i)
    if (b.has(i)) r.d[i] = a.has(i) ? a.d[i] - b.d[i] : -b.d[i];
  return r;
}
// (ab)' = a'b + ab'
template <std::size_t n>
IvDualN<n> operator*(const IvDualN<n>& a, const IvDualN<n>& b) {
  IvDualN<n> r{a.v * b.v, IvDualN<n>::zeros(), a.nz | b.nz};
  for (std::size_t i = 0; i < n; ++i) {
    if (a.has(i) && b.has(i))
      r.d[i] = a.d[i] * b.v + a.v * b.d[i];
    else if (a.has(i))
      r.d[i] = a.d[i] * b.v;
    else if (b.has(i))
      r.d[i] = a.v * b.d[i];
  }
  return r;
}
template <std::size_t n>
IvDualN<n> operator*(const Iv& k, const IvDualN<n>& a) {
  IvDualN<n> r{k * a.v, a.d, a.nz};
  for (std::size_t i = 0; i < n; ++i)
    if (a.has(i)) r.d[i] = k * a.d[i];
  return r;
}
template <std::size_t n>
IvDualN<n> operator+(const Iv& k, const IvDualN<n>& a) {
  return {k + a.v, a.d, a.nz};
}
// u = φ(a): u' = φ'(a) a'
template <std::size_t n>
IvDualN<n> chain(const IvDualN<n>& a, const Iv& f, const Iv& f1) {
  IvDualN<n> r{f, a.d, a.nz};
  for (std::size_t i = 0; i < n; ++i)
    if (a.has(i)) r.d[i] = f1 * a.d[i];
  return r;
}
// (a²)' = 2a a'
template <std::size_t n>
IvDualN<n> sqr(const IvDualN<n>& a) {
  return chain(a, sqr(a.v), Iv(2.0) * a.v);
}
template <std::size_t n>
IvDualN<n> at_least_one(const IvDualN<n>& a) {
  return {at_least_one(a.v), a.d, a.nz};
}
// (a/b)' = (a' − (a/b) b')/b
template <std::size_t n>
IvDualN<n> operator/(const IvDualN<n>& a, const IvDualN<n>& b) {
  IvDualN<n> r{a.v / b.v, IvDualN<n>::zeros(), a.nz | b.nz};
  for (std::size_t i = 0; i < n; ++i) {
    if (!r.has(i)) continue;
    Iv t = a.has(i) ? a.d[i] : Iv(0.0);
    if (b.has(i)) t = t - r.v * b.d[i];
    r.d[i] = t / b.v;
  }
  return r;
}
// (√a)' = 1/(2√a); a's value part intersected with [0, ∞) (nn_sqrt: x ≥ 0 known)
template <std::size_t n>
IvDualN<n> nn_sqrt(const IvDualN<n>& a) {
  const Iv r = nn_sqrt(a.v);
  return chain(a, r, Iv(1.0) / (Iv(2.0) * r));
}
// √a for a ≥ 0 known (d, 4 + |f_12|²): as nn_sqrt.
template <std::size_t n>
IvDualN<n> sqrt(const IvDualN<n>& a) {
  return nn_sqrt(a);
}
// φ = x^(−3/2): φ' = −(3/2) φ / x
template <std::size_t n>
IvDualN<n> rpow32(const IvDualN<n>& a) {
  const Iv f = rpow32(a.v);
  return chain(a, f, Iv(-1.5) * (f / a.v));
}

}  // namespace skateproof::checker
