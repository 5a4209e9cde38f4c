#pragma once
/// Truncated Taylor series as a scalar (the fourth kind after double, autodiff and Interval):
/// Series<C> holds the coefficients a_0..a_K of a(τ) = Σ a_k τ^k, each of type C (Interval for
/// validated integration, double for tests, AD<N, Interval> for the Jacobian of a Taylor map).
/// Formulas written once on a scalar T evaluate on Series<C> unchanged, and give the Taylor
/// coefficients of the composite function of τ: "one formula, many scalars".
///
/// The recurrences are the classical ones of automatic Taylor differentiation (Moore 1966;
/// Griewank & Walther, Evaluating Derivatives, ch. 13; the power-series arithmetic of kv's
/// psa.hpp), each coefficient a finite sum of ring operations on C and one division by an
/// exact integer k; the order-0 coefficient is the function of a_0 (for Interval: the
/// project's proven enclosures sin, cos, tanh, atan, sqrt). With C = Interval every coefficient
/// is an enclosure of the exact one for every series whose coefficients lie in the operands'.
///
/// The order K: every series built while a SeriesOrder scope is active has K + 1 coefficients
/// (constants too, zero above order 0), so that operands always match. Binary operations on
/// series of different lengths (a bug) throw std::logic_error.
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <vector>

#include "skateproof/scalar/autodiff.hpp"
#include "skateproof/scalar/interval.hpp"

namespace skateproof {

namespace series_detail {
inline thread_local int order = 0;
}  // namespace series_detail

/// Sets the order K of the series built on this thread in its lifetime (nested: restored).
class SeriesOrder {
 public:
  explicit SeriesOrder(int k) : saved_(series_detail::order) {
    if (k < 0) throw std::logic_error("SeriesOrder: negative order");
    series_detail::order = k;
  }
  ~SeriesOrder() { series_detail::order = saved_; }
  SeriesOrder(const SeriesOrder&) = delete;
  SeriesOrder& operator=(const SeriesOrder&) = delete;
  static int current() { return series_detail::order; }

 private:
  int saved_;
};

template <typename C>
class Series {
 public:
  using Coefficient = C;
  /// The zero series of the current order.
  Series() : a_(std::size_t(SeriesOrder::current()) + 1, lit<C>(0.0)) {}
  /// A constant c (exact for double; an enclosure stays one for Interval).
  Series(double c) : Series() { a_[0] = lit<C>(c); }           // NOLINT: implicit, as for T(0.5)
  Series(const Interval& c) : Series() { a_[0] = lit<C>(c); }  // NOLINT
  template <typename D, std::enable_if_t<std::is_same_v<D, C> && !std::is_same_v<D, double> &&
                                             !std::is_same_v<D, Interval>,
                                         int> = 0>
  explicit Series(const D& c) : Series() {
    a_[0] = c;
  }
  /// The variable τ shifted: c + τ (the independent variable of an ODE step is t0 + τ).
  static Series variable(const C& c) {
    Series s;
    s.a_[0] = c;
    if (s.a_.size() > 1) s.a_[1] = lit<C>(1.0);
    return s;
  }
  static Series from_coefficients(std::vector<C> a) {
    Series s;
    s.a_ = std::move(a);
    return s;
  }
  int order() const { return int(a_.size()) - 1; }
  const C& operator[](int k) const { return a_[std::size_t(k)]; }
  C& operator[](int k) { return a_[std::size_t(k)]; }
  const std::vector<C>& coefficients() const { return a_; }

  Series& operator+=(const Series& b) {
    check(b);
    for (std::size_t k = 0; k < a_.size(); ++k) a_[k] += b.a_[k];
    return *this;
  }
  Series& operator-=(const Series& b) {
    check(b);
    for (std::size_t k = 0; k < a_.size(); ++k) a_[k] -= b.a_[k];
    return *this;
  }
  Series& operator*=(const Series& b) { return *this = *this * b; }
  Series& operator/=(const Series& b) { return *this = *this / b; }
  Series operator-() const {
    Series r = *this;
    for (C& x : r.a_) x = -x;
    return r;
  }
  void check(const Series& b) const {
    if (b.a_.size() != a_.size()) throw std::logic_error("Series: operands of different order");
  }

  friend Series operator+(Series a, const Series& b) { return a += b; }
  friend Series operator-(Series a, const Series& b) { return a -= b; }
  /// Cauchy product: (ab)_k = Σ_{j ≤ k} a_j b_{k−j}.
  friend Series operator*(const Series& a, const Series& b) {
    a.check(b);
    Series r;
    const int K = a.order();
    for (int k = 0; k <= K; ++k) {
      C s = a[0] * b[k];
      for (int j = 1; j <= k; ++j) s += a[j] * b[k - j];
      r[k] = s;
    }
    return r;
  }
  /// q = a/b: q_k = (a_k − Σ_{j<k} q_j b_{k−j}) / b_0.
  friend Series operator/(const Series& a, const Series& b) {
    a.check(b);
    Series r;
    const int K = a.order();
    for (int k = 0; k <= K; ++k) {
      C s = a[k];
      for (int j = 0; j < k; ++j) s -= r[j] * b[k - j];
      r[k] = s / b[0];
    }
    return r;
  }
  // Mixed with double and Interval constants (as the formulas write T(c) * x or c * x).
  friend Series operator*(const Series& a, double c) { return scaled(a, lit<C>(c)); }
  friend Series operator*(double c, const Series& a) { return scaled(a, lit<C>(c)); }
  friend Series operator/(const Series& a, double c) {
    Series r = a;
    const C cc = lit<C>(c);
    for (C& x : r.a_) x = x / cc;
    return r;
  }
  friend Series operator+(Series a, double c) {
    a.a_[0] += lit<C>(c);
    return a;
  }
  friend Series operator+(double c, Series a) { return a + c; }
  friend Series operator-(Series a, double c) {
    a.a_[0] -= lit<C>(c);
    return a;
  }
  friend Series operator-(double c, const Series& a) { return -a + c; }
  friend Series operator/(double c, const Series& b) { return Series(c) / b; }

 private:
  static Series scaled(Series a, const C& c) {
    for (C& x : a.a_) x = x * c;
    return a;
  }
  std::vector<C> a_;
};

namespace series_detail {
/// 1/k as a C: exact division of an exact integer (for Interval, directed rounding).
template <typename C>
C over(const C& x, int k) {
  return x / lit<C>(double(k));
}
/// y with y' = a' g (y_0 given): y_k = (1/k) Σ_{j=1}^{k} j a_j g_{k−j}, for k ≥ 1, where
/// g's coefficients up to k−1 must be known (they may depend on y_0..y_{k−1}).
template <typename C>
C integral_term(const Series<C>& a, const Series<C>& g, int k) {
  C s = lit<C>(double(1)) * a[1] * g[k - 1];
  for (int j = 2; j <= k; ++j) s += lit<C>(double(j)) * a[j] * g[k - j];
  return over(s, k);
}
}  // namespace series_detail

namespace series_detail {
/// The pair (s, c) with s' = a' c and c' = σ a' s from (s_0, c_0): σ = −1 for (sin, cos),
/// +1 for (sinh, cosh).
template <typename C>
SinCos<Series<C>> pair(const Series<C>& a, const C& s0, const C& c0, bool hyperbolic) {
  Series<C> s, c;
  s[0] = s0;
  c[0] = c0;
  for (int k = 1; k <= a.order(); ++k) {
    s[k] = integral_term(a, c, k);
    const C t = integral_term(a, s, k);
    c[k] = hyperbolic ? t : -t;
  }
  return {s, c};
}
}  // namespace series_detail

/// sin and cos together: s' = a' c, c' = −a' s.
template <typename C>
SinCos<Series<C>> sin_cos(const Series<C>& a) {
  using std::cos;
  using std::sin;
  return series_detail::pair(a, C(sin(a[0])), C(cos(a[0])), false);
}
template <typename C>
Series<C> sin(const Series<C>& a) {
  return sin_cos(a).s;
}
template <typename C>
Series<C> cos(const Series<C>& a) {
  return sin_cos(a).c;
}
/// tanh: y' = a' (1 − y²), the factor's coefficients from y's known ones.
template <typename C>
Series<C> tanh(const Series<C>& a) {
  using std::tanh;
  Series<C> y, d;
  y[0] = tanh(a[0]);
  const int K = a.order();
  for (int k = 1; k <= K; ++k) {
    const int m = k - 1;  // d_m = δ_{m0} − Σ_{i ≤ m} y_i y_{m−i}
    C s = y[0] * y[m];
    for (int i = 1; i <= m; ++i) s += y[i] * y[m - i];
    d[m] = (m == 0 ? lit<C>(1.0) : lit<C>(0.0)) - s;
    y[k] = series_detail::integral_term(a, d, k);
  }
  return y;
}
/// cosh and sinh of an Interval from the proven tanh, cosh = 1/sqrt(1 − tanh²) and
/// sinh = tanh·cosh: sound by interval arithmetic (loose where |tanh| → 1). Eigen's tanh rule
/// for AutoDiffScalar differentiates through cosh, so AD<N, Interval> needs them.
inline Interval cosh(const Interval& x) {
  const Interval t = tanh(x);
  return Interval(1.0) / sqrt(Interval(1.0) - sqr(t));
}
inline Interval sinh(const Interval& x) { return tanh(x) * cosh(x); }
/// cosh (for Eigen's tanh rule on AD<1, Series<C>>), with sinh: c' = a' s, s' = a' c.
template <typename C>
Series<C> cosh(const Series<C>& a) {
  using std::cosh;
  using std::sinh;
  return series_detail::pair(a, C(sinh(a[0])), C(cosh(a[0])), true).c;
}
/// sinh, the other half of cosh's pair.
template <typename C>
Series<C> sinh(const Series<C>& a) {
  using std::cosh;
  using std::sinh;
  return series_detail::pair(a, C(sinh(a[0])), C(cosh(a[0])), true).s;
}
/// atan: y' = a' / (1 + a²).
template <typename C>
Series<C> atan(const Series<C>& a) {
  using std::atan;
  const Series<C> g = Series<C>(1.0) / (Series<C>(1.0) + sqr(a));
  Series<C> y;
  y[0] = atan(a[0]);
  for (int k = 1; k <= a.order(); ++k) y[k] = series_detail::integral_term(a, g, k);
  return y;
}
/// sqrt: y² = a, y_k = (a_k − Σ_{j=1}^{k−1} y_j y_{k−j}) / (2 y_0). For Interval, a_0 must be
/// certainly positive beyond order 0 (y_0 = 0 makes the division unbounded: sound, useless).
template <typename C>
Series<C> sqrt(const Series<C>& a) {
  using std::sqrt;
  Series<C> y;
  y[0] = sqrt(a[0]);
  const C two_y0 = lit<C>(2.0) * y[0];
  for (int k = 1; k <= a.order(); ++k) {
    C s = a[k];
    for (int j = 1; j < k; ++j) s -= y[j] * y[k - j];
    y[k] = s / two_y0;
  }
  return y;
}
/// a², with the order-0 coefficient sqr(a_0) (tight for an interval containing 0) and the
/// symmetric Cauchy sum 2 Σ_{j<k−j} a_j a_{k−j} (+ a_{k/2}², by sqr, for even k).
template <typename C>
Series<C> sqr(const Series<C>& a) {
  Series<C> r;
  for (int k = 0; k <= a.order(); ++k) {
    C s = lit<C>(0.0);
    for (int j = 0; 2 * j < k; ++j) s += a[j] * a[k - j];
    s = lit<C>(2.0) * s;
    if (k % 2 == 0) s += sqr(a[k / 2]);
    r[k] = s;
  }
  return r;
}

/// Σ a_k τ^k at τ (Horner), e.g. τ = [0, h] for the range over a step.
template <typename C, typename X>
C evaluate(const Series<C>& a, const X& tau) {
  C r = a[a.order()];
  for (int k = a.order() - 1; k >= 0; --k) r = r * tau + a[k];
  return r;
}

}  // namespace skateproof

namespace Eigen {

/// Series<C> as an Eigen scalar (the closed-loop formulas hold Vec3<T>, Mat3<T>) and as the
/// value type of AutoDiffScalar (ẋ* by a directional derivative). No comparisons, as for
/// Interval: algorithms that pivot do not compile for it.
template <typename C>
struct NumTraits<skateproof::Series<C>> : GenericNumTraits<skateproof::Series<C>> {
  using Real = skateproof::Series<C>;
  using NonInteger = skateproof::Series<C>;
  using Nested = skateproof::Series<C>;
  using Literal = double;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1 };
  enum { ReadCost = 20, AddCost = 40, MulCost = 400 };
  static int digits10() { return std::numeric_limits<double>::digits10; }
  static int digits() { return std::numeric_limits<double>::digits; }
};

template <typename C, typename BinaryOp>
struct ScalarBinaryOpTraits<skateproof::Series<C>, double, BinaryOp> {
  using ReturnType = skateproof::Series<C>;
};
template <typename C, typename BinaryOp>
struct ScalarBinaryOpTraits<double, skateproof::Series<C>, BinaryOp> {
  using ReturnType = skateproof::Series<C>;
};

}  // namespace Eigen
