#pragma once
/// Arb balls and first-order duals over them: the checker's own rigorous arithmetic
/// (deliberately not the certifier's Boost interval type).
#include <arb.h>

#include <array>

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
  ~Ball() { arb_clear(x_); }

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

/// f and its gradient in (α1, α2, η̄): forward-mode first derivatives over balls.
struct Dual {
  Ball v;
  std::array<Ball, 3> d;
};

inline Dual operator+(const Dual& a, const Dual& b) {
  return {a.v + b.v, {a.d[0] + b.d[0], a.d[1] + b.d[1], a.d[2] + b.d[2]}};
}
inline Dual operator-(const Dual& a, const Dual& b) {
  return {a.v - b.v, {a.d[0] - b.d[0], a.d[1] - b.d[1], a.d[2] - b.d[2]}};
}
inline Dual operator-(const Dual& a) { return {-a.v, {-a.d[0], -a.d[1], -a.d[2]}}; }
// (ab)' = a'b + ab'
inline Dual operator*(const Dual& a, const Dual& b) {
  return {a.v * b.v,
          {a.d[0] * b.v + a.v * b.d[0], a.d[1] * b.v + a.v * b.d[1], a.d[2] * b.v + a.v * b.d[2]}};
}
inline Dual operator*(const Ball& k, const Dual& a) { return {k * a.v, {k * a.d[0], k * a.d[1], k * a.d[2]}}; }
inline Dual operator+(const Ball& k, const Dual& a) { return {k + a.v, a.d}; }
// (a²)' = 2a a'
inline Dual sqr(const Dual& a) {
  const Ball t = Ball(2.0) * a.v;
  return {sqr(a.v), {t * a.d[0], t * a.d[1], t * a.d[2]}};
}
inline Dual at_least_one(const Dual& a) { return {at_least_one(a.v), a.d}; }
// (a/b)' = (a' − (a/b) b')/b
inline Dual operator/(const Dual& a, const Dual& b) {
  Ball q = a.v / b.v;
  return {q,
          {(a.d[0] - q * b.d[0]) / b.v, (a.d[1] - q * b.d[1]) / b.v, (a.d[2] - q * b.d[2]) / b.v}};
}
// (√a)' = a'/(2√a)
inline Dual sqrt(const Dual& a) {
  Ball r = sqrt(a.v);
  Ball two_r = Ball(2.0) * r;
  return {r, {a.d[0] / two_r, a.d[1] / two_r, a.d[2] / two_r}};
}

/// f, its gradient and Hessian in (α1, α2, η̄): second-order forward mode over balls, for
/// the Taylor form. h holds H00 H01 H02 H11 H12 H22.
struct Jet2 {
  Ball v;
  std::array<Ball, 3> g;
  std::array<Ball, 6> h;
};

inline constexpr int kH[3][3] = {{0, 1, 2}, {1, 3, 4}, {2, 4, 5}};
inline constexpr int kHi[6] = {0, 0, 0, 1, 1, 2}, kHj[6] = {0, 1, 2, 1, 2, 2};

inline Jet2 operator+(const Jet2& a, const Jet2& b) {
  Jet2 r{a.v + b.v, {}, {}};
  for (int i = 0; i < 3; ++i) r.g[i] = a.g[i] + b.g[i];
  for (int i = 0; i < 6; ++i) r.h[i] = a.h[i] + b.h[i];
  return r;
}
inline Jet2 operator-(const Jet2& a, const Jet2& b) {
  Jet2 r{a.v - b.v, {}, {}};
  for (int i = 0; i < 3; ++i) r.g[i] = a.g[i] - b.g[i];
  for (int i = 0; i < 6; ++i) r.h[i] = a.h[i] - b.h[i];
  return r;
}
inline Jet2 operator+(const Ball& k, const Jet2& a) { return {k + a.v, a.g, a.h}; }
inline Jet2 operator*(const Ball& k, const Jet2& a) {
  Jet2 r{k * a.v, {}, {}};
  for (int i = 0; i < 3; ++i) r.g[i] = k * a.g[i];
  for (int i = 0; i < 6; ++i) r.h[i] = k * a.h[i];
  return r;
}
// (ab)_ij = a_ij b + a_i b_j + a_j b_i + a b_ij
inline Jet2 operator*(const Jet2& a, const Jet2& b) {
  Jet2 r{a.v * b.v, {}, {}};
  for (int i = 0; i < 3; ++i) r.g[i] = a.g[i] * b.v + a.v * b.g[i];
  for (int k = 0; k < 6; ++k) {
    const int i = kHi[k], j = kHj[k];
    r.h[k] = a.h[k] * b.v + a.v * b.h[k] + a.g[i] * b.g[j] + a.g[j] * b.g[i];
  }
  return r;
}
// u = φ(a): u_i = φ' a_i, u_ij = φ'' a_i a_j + φ' a_ij
inline Jet2 chain(const Jet2& a, Ball f, const Ball& f1, const Ball& f2) {
  Jet2 r{std::move(f), {}, {}};
  for (int i = 0; i < 3; ++i) r.g[i] = f1 * a.g[i];
  for (int k = 0; k < 6; ++k) r.h[k] = f2 * (a.g[kHi[k]] * a.g[kHj[k]]) + f1 * a.h[k];
  return r;
}
inline Jet2 sqr(const Jet2& a) {
  return chain(a, sqr(a.v), Ball(2.0) * a.v, Ball(2.0));
}
// φ = 1/x: φ' = −φ², φ'' = 2φ³
inline Jet2 operator/(const Jet2& a, const Jet2& b) {
  const Ball f = Ball(1.0) / b.v;
  const Ball f2 = sqr(f);
  return a * chain(b, f, -f2, Ball(2.0) * f2 * f);
}
// φ = √x: φ' = 1/(2φ), φ'' = −φ'/(2x)
inline Jet2 sqrt(const Jet2& a) {
  const Ball f = sqrt(a.v);
  const Ball f1 = Ball(1.0) / (Ball(2.0) * f);
  return chain(a, f, f1, -f1 / (Ball(2.0) * a.v));
}
inline Jet2 at_least_one(const Jet2& a) { return {at_least_one(a.v), a.g, a.h}; }

}  // namespace skateproof::checker
