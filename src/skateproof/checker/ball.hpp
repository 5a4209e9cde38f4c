#pragma once
/// Arb balls and first-order duals over them: the checker's own rigorous arithmetic
/// (deliberately not the certifier's Boost interval type).
#include <arb.h>

#include <array>
#include <cstddef>
#include <limits>
#include <utility>

namespace skateproof::checker {

/// Working precision in bits; above binary64 so the checker's rounding is finer than the writer's.
inline constexpr slong kPrec = 64;

/// RAII owner of one arb_t; every operation is rigorous (encloses the exact result).
class Ball {
 public:
  Ball() { arb_init(x_); }
  explicit Ball(double d) {
    arb_init(x_);
    arb_set_d(x_, d);  // exact
  }
  Ball(const Ball& o) {
    arb_init(x_);
    arb_set(x_, o.x_);
  }
  Ball(Ball&& o) noexcept {
    arb_init(x_);
    arb_swap(x_, o.x_);
  }
  Ball& operator=(const Ball& o) {
    arb_set(x_, o.x_);
    return *this;
  }
  Ball& operator=(Ball&& o) noexcept {
    arb_swap(x_, o.x_);
    return *this;
  }
  // arb_clear frees only a heap mantissa (more than ARF_NOPTR_LIMBS limbs) or a heap
  // exponent (an fmpz beyond a word); at kPrec bits neither usually exists, so the library
  // call is made only when one does (the same effect, without the call on every temporary).
  ~Ball() {
    if (ARF_HAS_PTR(arb_midref(x_)) || COEFF_IS_MPZ(*ARF_EXPREF(arb_midref(x_))) ||
        COEFF_IS_MPZ(*MAG_EXPREF(arb_radref(x_))))
      arb_clear(x_);
  }

  arb_ptr get() { return x_; }
  arb_srcptr get() const { return x_; }

 private:
  arb_t x_;
};

inline Ball operator+(const Ball& a, const Ball& b) {
  Ball r;
  arb_add(r.get(), a.get(), b.get(), kPrec);
  return r;
}
inline Ball operator-(const Ball& a, const Ball& b) {
  Ball r;
  arb_sub(r.get(), a.get(), b.get(), kPrec);
  return r;
}
inline Ball operator-(const Ball& a) {
  Ball r;
  arb_neg(r.get(), a.get());
  return r;
}
inline Ball operator*(const Ball& a, const Ball& b) {
  Ball r;
  arb_mul(r.get(), a.get(), b.get(), kPrec);
  return r;
}
inline Ball operator/(const Ball& a, const Ball& b) {
  Ball r;
  arb_div(r.get(), a.get(), b.get(), kPrec);
  return r;
}
inline Ball sqrt(const Ball& a) {
  Ball r;
  arb_sqrt(r.get(), a.get(), kPrec);
  return r;
}
inline Ball atan(const Ball& a) {
  Ball r;
  arb_atan(r.get(), a.get(), kPrec);
  return r;
}
/// a², kept non-negative (a ball product a·a alone may dip below 0).
inline Ball sqr(const Ball& a) {
  Ball r;
  arb_mul(r.get(), a.get(), a.get(), kPrec);
  arb_nonnegative_part(r.get(), r.get());
  return r;
}
/// a ∩ [1, ∞), for a quantity known to be ≥ 1 (a wide ball product may reach below 0).
inline Ball at_least_one(const Ball& a) {
  const Ball one(1.0);
  Ball r = a - one;
  arb_nonnegative_part(r.get(), r.get());
  return one + r;
}
/// Upper bound of |a| as a ball with zero radius.
inline Ball abs_upper(const Ball& a) {
  arf_t u;
  arf_init(u);
  arb_get_abs_ubound_arf(u, a.get(), kPrec);
  Ball r;
  arb_set_arf(r.get(), u);
  arf_clear(u);
  return r;
}

/// Ball with centre `c` and radius |r| added.
inline Ball widen(Ball c, const Ball& r) {
  arb_add_error(c.get(), r.get());
  return c;
}

/// 0 ± |r|.
inline Ball zero_pm(const Ball& r) {
  Ball z;
  arb_add_error(z.get(), r.get());
  return z;
}

/// Rounded-down double lower bound of sign·x (−∞ when x is not finite).
inline double lower_of(const Ball& x, int sign) {
  const Ball y = sign > 0 ? x : -x;
  if (!arb_is_finite(y.get())) return -std::numeric_limits<double>::infinity();
  arf_t lo;
  arf_init(lo);
  arb_get_lbound_arf(lo, y.get(), kPrec);
  const double d = arf_get_d(lo, ARF_RND_FLOOR);
  arf_clear(lo);
  return d;
}

/// Rounded-up double upper bound of sign·x (+∞ when x is not finite).
inline double upper_of(const Ball& x, int sign) { return -lower_of(x, -sign); }

/// Rounded-up double upper bound of |x|.
inline double upper_abs_d(const Ball& x) {
  if (!arb_is_finite(x.get())) return std::numeric_limits<double>::infinity();
  arf_t u;
  arf_init(u);
  arb_get_abs_ubound_arf(u, x.get(), kPrec);
  const double d = arf_get_d(u, ARF_RND_CEIL);
  arf_clear(u);
  return d;
}

/// min { a·b : a ∈ A, b ∈ B } rounded down, as an exact ball: the interval product's lower
/// end, which a ball product (midpoint ± radius) overestimates when A or B is off-centre.
inline Ball lower_prod(const Ball& a, const Ball& b) {
  Ball r;
  if (!arb_is_finite(a.get()) || !arb_is_finite(b.get())) {
    arb_indeterminate(r.get());
    return r;
  }
  arf_t e[4], p, m;
  for (auto& x : e) arf_init(x);
  arf_init(p);
  arf_init(m);
  arb_get_lbound_arf(e[0], a.get(), kPrec);
  arb_get_ubound_arf(e[1], a.get(), kPrec);
  arb_get_lbound_arf(e[2], b.get(), kPrec);
  arb_get_ubound_arf(e[3], b.get(), kPrec);
  for (int i = 0; i < 2; ++i)
    for (int j = 2; j < 4; ++j) {
      arf_mul(p, e[i], e[j], kPrec, ARF_RND_FLOOR);
      if ((i == 0 && j == 2) || arf_cmp(p, m) < 0) arf_set(m, p);
    }
  arb_set_arf(r.get(), m);
  for (auto& x : e) arf_clear(x);
  arf_clear(p);
  arf_clear(m);
  return r;
}

/// x^(−3/2) for a ball of positive reals (1/D³ with x = D² = 1 + w² in (36)): monotone,
/// so rsqrt then a cube of a positive ball is close to the exact range.
inline Ball rpow32(const Ball& x) {
  Ball r;
  arb_rsqrt(r.get(), x.get(), kPrec);
  return r * r * r;
}

/// An exact interval [a, b] (a ≤ b doubles) as a ball containing it.
inline Ball interval(double a, double b) {
  arf_t lo, hi;
  arf_init(lo);
  arf_init(hi);
  arf_set_d(lo, a);
  arf_set_d(hi, b);
  Ball r;
  arb_set_interval_arf(r.get(), lo, hi, kPrec);
  arf_clear(lo);
  arf_clear(hi);
  return r;
}

/// f and its gradient in n variables ((α1, α2, η̄) for the raw determinant, (α1, α2) for the
/// closed form): forward-mode first derivatives over balls.
///
/// `nz` says which derivatives may be nonzero: a derivative whose bit is clear is exactly 0
/// (its ball is the exact zero, never written), because the function does not depend on
/// that variable (sin α1 does not depend on α2 or η̄, and neither does anything computed from
/// α1 alone). The operations skip those components: their exact result is 0, so the skipped
/// operations would only have computed the zero (or, from an unbounded operand, a ball
/// containing it). The default is every bit set (no claim), so a dual built without a mask
/// is handled as before.
template <std::size_t n>
struct DualN {
  Ball v;
  std::array<Ball, n> d;
  unsigned nz = (1u << n) - 1;
  bool has(std::size_t i) const { return ((nz >> i) & 1u) != 0; }
};
using Dual = DualN<3>;

// Linear operations act on the value and every derivative alike.
// The dual operations below write each component in place (no temporary balls): the same
// rigorous Arb operations, fewer allocations; a'b + ab' as one fused arb_addmul (one rounding).
// a ± b: `op` (arb_add, arb_sub) where both derivatives may be nonzero, a's copied where
// only it may be, and `b_only` (arb_set, arb_neg) of b's where only b's may be.
template <std::size_t n>
DualN<n> linear(const DualN<n>& a, const DualN<n>& b,
                void (*op)(arb_ptr, arb_srcptr, arb_srcptr, slong),
                void (*b_only)(arb_ptr, arb_srcptr)) {
  DualN<n> r;
  r.nz = a.nz | b.nz;
  op(r.v.get(), a.v.get(), b.v.get(), kPrec);
  for (std::size_t i = 0; i < n; ++i) {
    if (a.has(i) && b.has(i))
      op(r.d[i].get(), a.d[i].get(), b.d[i].get(), kPrec);
    else if (a.has(i))
      arb_set(r.d[i].get(), a.d[i].get());
    else if (b.has(i))
      b_only(r.d[i].get(), b.d[i].get());
  }
  return r;
}
template <std::size_t n>
DualN<n> operator+(const DualN<n>& a, const DualN<n>& b) {
  return linear(a, b, arb_add, arb_set);
}
template <std::size_t n>
DualN<n> operator-(const DualN<n>& a, const DualN<n>& b) {
  return linear(a, b, arb_sub, arb_neg);
}
template <std::size_t n>
DualN<n> operator-(const DualN<n>& a) {
  DualN<n> r{-a.v, {}, a.nz};
  for (std::size_t i = 0; i < n; ++i)
    if (a.has(i)) arb_neg(r.d[i].get(), a.d[i].get());
  return r;
}
// (ab)' = a'b + ab'
template <std::size_t n>
DualN<n> operator*(const DualN<n>& a, const DualN<n>& b) {
  DualN<n> r;
  r.nz = a.nz | b.nz;
  arb_mul(r.v.get(), a.v.get(), b.v.get(), kPrec);
  for (std::size_t i = 0; i < n; ++i) {
    if (a.has(i) && b.has(i)) {
      arb_mul(r.d[i].get(), a.d[i].get(), b.v.get(), kPrec);
      arb_addmul(r.d[i].get(), a.v.get(), b.d[i].get(), kPrec);
    } else if (a.has(i)) {
      arb_mul(r.d[i].get(), a.d[i].get(), b.v.get(), kPrec);
    } else if (b.has(i)) {
      arb_mul(r.d[i].get(), a.v.get(), b.d[i].get(), kPrec);
    }
  }
  return r;
}
template <std::size_t n>
DualN<n> operator*(const Ball& k, const DualN<n>& a) {
  DualN<n> r;
  r.nz = a.nz;
  arb_mul(r.v.get(), k.get(), a.v.get(), kPrec);
  for (std::size_t i = 0; i < n; ++i)
    if (a.has(i)) arb_mul(r.d[i].get(), k.get(), a.d[i].get(), kPrec);
  return r;
}
template <std::size_t n>
DualN<n> operator+(const Ball& k, const DualN<n>& a) {
  return {k + a.v, a.d, a.nz};
}
// u = φ(a): u' = φ'(a) a'
template <std::size_t n>
DualN<n> chain(const DualN<n>& a, Ball f, const Ball& f1) {
  DualN<n> r{std::move(f), {}, a.nz};
  for (std::size_t i = 0; i < n; ++i)
    if (a.has(i)) arb_mul(r.d[i].get(), f1.get(), a.d[i].get(), kPrec);
  return r;
}
// (a²)' = 2a a' (the doubling exact)
template <std::size_t n>
DualN<n> sqr(const DualN<n>& a) {
  Ball two_a;
  arb_mul_2exp_si(two_a.get(), a.v.get(), 1);
  return chain(a, sqr(a.v), two_a);
}
template <std::size_t n>
DualN<n> at_least_one(const DualN<n>& a) {
  return {at_least_one(a.v), a.d, a.nz};
}
// (a/b)' = (a' − (a/b) b')/b
template <std::size_t n>
DualN<n> operator/(const DualN<n>& a, const DualN<n>& b) {
  DualN<n> r;
  r.nz = a.nz | b.nz;
  arb_div(r.v.get(), a.v.get(), b.v.get(), kPrec);
  Ball t;
  for (std::size_t i = 0; i < n; ++i) {
    if (!r.has(i)) continue;
    if (a.has(i))
      arb_set(t.get(), a.d[i].get());
    else
      arb_zero(t.get());
    if (b.has(i)) arb_submul(t.get(), r.v.get(), b.d[i].get(), kPrec);
    arb_div(r.d[i].get(), t.get(), b.v.get(), kPrec);
  }
  return r;
}
// (√a)' = a'/(2√a)
template <std::size_t n>
DualN<n> sqrt(const DualN<n>& a) {
  Ball r = sqrt(a.v);
  const Ball two_r = Ball(2.0) * r;
  return chain(a, std::move(r), Ball(1.0) / two_r);
}
// atan' = 1/(1 + a²)
template <std::size_t n>
DualN<n> atan(const DualN<n>& a) {
  return chain(a, atan(a.v), Ball(1.0) / (Ball(1.0) + sqr(a.v)));
}
// φ = x^(−3/2): φ' = −(3/2) φ / x
template <std::size_t n>
DualN<n> rpow32(const DualN<n>& a) {
  Ball f = rpow32(a.v);
  const Ball f1 = Ball(-1.5) * (f / a.v);
  return chain(a, std::move(f), f1);
}

/// f, its gradient and Hessian in n variables: second-order forward mode over balls, for
/// the Taylor form. h holds the upper triangle row by row (n = 3: H00 H01 H02 H11 H12 H22).
template <std::size_t n>
struct JetN {
  static constexpr std::size_t m = n * (n + 1) / 2;
  Ball v;
  std::array<Ball, n> g;
  std::array<Ball, m> h;
};
using Jet2 = JetN<3>;

/// Index tables of the upper triangle: hi[k], hj[k] for entry k; at[i][j] the entry of (i, j).
template <std::size_t n>
struct HessIndex {
  std::array<int, n*(n + 1) / 2> hi{}, hj{};
  std::array<std::array<int, n>, n> at{};
  constexpr HessIndex() {
    int k = 0;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i; j < n; ++j, ++k) {
        hi[static_cast<std::size_t>(k)] = static_cast<int>(i);
        hj[static_cast<std::size_t>(k)] = static_cast<int>(j);
        at[i][j] = at[j][i] = k;
      }
  }
};
template <std::size_t n>
inline constexpr HessIndex<n> kHess{};

inline constexpr int kH[3][3] = {{0, 1, 2}, {1, 3, 4}, {2, 4, 5}};

template <std::size_t n, class Op>
JetN<n> zip(const JetN<n>& a, const JetN<n>& b, Op op) {
  JetN<n> r{op(a.v, b.v), {}, {}};
  for (std::size_t i = 0; i < n; ++i) r.g[i] = op(a.g[i], b.g[i]);
  for (std::size_t i = 0; i < JetN<n>::m; ++i) r.h[i] = op(a.h[i], b.h[i]);
  return r;
}
template <std::size_t n>
JetN<n> operator+(const JetN<n>& a, const JetN<n>& b) {
  return zip(a, b, [](const Ball& x, const Ball& y) { return x + y; });
}
template <std::size_t n>
JetN<n> operator-(const JetN<n>& a, const JetN<n>& b) {
  return zip(a, b, [](const Ball& x, const Ball& y) { return x - y; });
}
template <std::size_t n>
JetN<n> operator+(const Ball& k, const JetN<n>& a) {
  return {k + a.v, a.g, a.h};
}
template <std::size_t n>
JetN<n> operator*(const Ball& k, const JetN<n>& a) {
  JetN<n> r{k * a.v, {}, {}};
  for (std::size_t i = 0; i < n; ++i) r.g[i] = k * a.g[i];
  for (std::size_t i = 0; i < JetN<n>::m; ++i) r.h[i] = k * a.h[i];
  return r;
}
// (ab)_ij = a_ij b + a_i b_j + a_j b_i + a b_ij
template <std::size_t n>
JetN<n> operator*(const JetN<n>& a, const JetN<n>& b) {
  JetN<n> r{a.v * b.v, {}, {}};
  for (std::size_t i = 0; i < n; ++i) r.g[i] = a.g[i] * b.v + a.v * b.g[i];
  for (std::size_t k = 0; k < JetN<n>::m; ++k) {
    const auto i = static_cast<std::size_t>(kHess<n>.hi[k]),
               j = static_cast<std::size_t>(kHess<n>.hj[k]);
    r.h[k] = a.h[k] * b.v + a.v * b.h[k] + a.g[i] * b.g[j] + a.g[j] * b.g[i];
  }
  return r;
}
// u = φ(a): u_i = φ' a_i, u_ij = φ'' a_i a_j + φ' a_ij
template <std::size_t n>
JetN<n> chain(const JetN<n>& a, Ball f, const Ball& f1, const Ball& f2) {
  JetN<n> r{std::move(f), {}, {}};
  for (std::size_t i = 0; i < n; ++i) r.g[i] = f1 * a.g[i];
  for (std::size_t k = 0; k < JetN<n>::m; ++k) {
    const auto i = static_cast<std::size_t>(kHess<n>.hi[k]),
               j = static_cast<std::size_t>(kHess<n>.hj[k]);
    r.h[k] = f2 * (a.g[i] * a.g[j]) + f1 * a.h[k];
  }
  return r;
}
template <std::size_t n>
JetN<n> sqr(const JetN<n>& a) {
  return chain(a, sqr(a.v), Ball(2.0) * a.v, Ball(2.0));
}
// φ = 1/x: φ' = −φ², φ'' = 2φ³
template <std::size_t n>
JetN<n> operator/(const JetN<n>& a, const JetN<n>& b) {
  const Ball f = Ball(1.0) / b.v;
  const Ball f2 = sqr(f);
  return a * chain(b, f, -f2, Ball(2.0) * f2 * f);
}
// φ = √x: φ' = 1/(2φ), φ'' = −φ'/(2x)
template <std::size_t n>
JetN<n> sqrt(const JetN<n>& a) {
  const Ball f = sqrt(a.v);
  const Ball f1 = Ball(1.0) / (Ball(2.0) * f);
  return chain(a, f, f1, -f1 / (Ball(2.0) * a.v));
}
// φ = x^(−3/2): φ' = −(3/2) φ/x, φ'' = (15/4) φ/x²
template <std::size_t n>
JetN<n> rpow32(const JetN<n>& a) {
  const Ball f = rpow32(a.v);
  const Ball q = f / a.v;
  return chain(a, f, Ball(-1.5) * q, Ball(3.75) * (q / a.v));
}
template <std::size_t n>
JetN<n> at_least_one(const JetN<n>& a) {
  return {at_least_one(a.v), a.g, a.h};
}

}  // namespace skateproof::checker
