#pragma once
/// Validated integration of x' = f(t, x) (N states): an interval Taylor method with Lohner's QR
/// wrapping control (R. Lohner 1987; N. Nedialkov, K. Jackson, G. Corliss 1999; the design of
/// kv's ode-lohner.hpp and CAPD's C0 solvers, written anew on the project's interval layer).
///
/// The vector field is written ONCE, as a functor templated on the scalar,
///   template <class T> void operator()(const T& t, const std::array<T, N>& x,
///                                      std::array<T, N>& dx) const;
/// and evaluated here on Interval (a-priori enclosure), Series<Interval> (Taylor coefficients
/// and remainder) and Series<AD<N, Interval>> (the Jacobian of the Taylor map).
///
/// The set. After each step the solutions from the initial set lie in
///   { x̂ + A r : r ∈ r̲ } ∩ hull,
/// x̂ a double point, A a double matrix (the last Q), r̲ an interval vector. One step of size h:
///  1. a-priori enclosure B with hull + [0, h] f([t, t+h], B) ⊆ B: by Picard–Lindelöf every
///     solution from hull exists on [t, t+h] and stays in B;
///  2. the Taylor polynomial T(x) = Σ_{k<K} c_k(t, x) h^k of the solution, and its Lagrange
///     remainder, componentwise h^K c_K(ξ, x(ξ)) ∈ h^K c_K([t, t+h], B);
///  3. by the mean value theorem on T over hull, for x = x̂ + A r:
///     φ_h(x) ∈ z + (J A) r̲, z = T(x̂) + h^K c_K([t, t+h], B), J = ∂T/∂x(hull);
///  4. Lohner: x̂' = mid z, A' = Q of a column-pivoted QR of mid(J A) diag(rad r̲),
///     r̲' = (A'⁻¹ J A) r̲ + A'⁻¹ (z − x̂'), with A'⁻¹ enclosed rigorously (Neumann series
///     bound on I − Aᵀ A), and hull' = (z + J A r̲) ∩ (x̂' + A' r̲').
/// Every operation on enclosures is an Interval operation (directed rounding, elementary
/// functions proven against MPFR); doubles only choose x̂, A and h, which need no proof.
#include <Eigen/Core>
#include <Eigen/QR>
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "skateproof/scalar/autodiff.hpp"
#include "skateproof/scalar/interval.hpp"
#include "skateproof/scalar/interval_eigen.hpp"
#include "skateproof/scalar/taylor.hpp"

namespace skateproof::validated {

template <int N>
using IVec = std::array<Interval, N>;

/// Test hook (the must-fail test): when ≥ 1, the Taylor coefficient of this order of every
/// solution is multiplied by 1 + 2⁻¹⁰, a deliberately wrong coefficient that a containment test
/// must catch. Never set outside tests.
inline thread_local int wrong_coefficient_hook = 0;

struct Options {
  int order = 14;          // K: Taylor terms 0..K−1, remainder of order K
  double tol = 1e-14;      // per-step size of the last Taylor term (chooses h)
  double h_max = 0.25;     // largest step
  double h_min = 1e-9;     // smaller: the run stops (no a-priori enclosure found)
  int apriori_tries = 12;  // halvings of h before giving up
  long max_steps = 1000000;
};

inline bool hull_of(const Interval& x, const Interval& y, Interval* out) {
  *out = Interval(std::min(x.lower(), y.lower()), std::max(x.upper(), y.upper()));
  return true;
}
inline bool subset_of(const Interval& a, const Interval& b) {
  return b.lower() <= a.lower() && a.upper() <= b.upper();
}
inline Interval intersect_or(const Interval& a, const Interval& b) {
  const double lo = std::max(a.lower(), b.lower()), hi = std::min(a.upper(), b.upper());
  // Both enclose the same true value, so they meet; were they not to (a bug), keep a.
  return lo <= hi ? Interval(lo, hi) : a;
}
inline double mid(const Interval& x) { return median(x); }
inline double rad(const Interval& x) {
  return (Interval(x.upper()) - Interval(x.lower())).upper() / 2;  // rounded up
}

/// Taylor coefficients c_0..c_K of the solution of x' = f(t, x) with x(t0) = x0, in the
/// coefficient type C (the iteration of automatic Taylor differentiation: coefficient k of
/// f(t, x(t)) needs x's coefficients 0..k only, and gives x_{k+1} = f_k / (k+1)).
template <int N, typename C, typename F>
std::array<std::vector<C>, N> solution_coefficients(const F& f, const C& t0,
                                                    const std::array<C, N>& x0, int K) {
  std::array<std::vector<C>, N> c;
  for (int i = 0; i < N; ++i) c[std::size_t(i)].assign(1, x0[std::size_t(i)]);
  for (int k = 0; k < K; ++k) {
    const SeriesOrder order(k);
    std::array<Series<C>, N> x, dx;
    for (int i = 0; i < N; ++i) x[std::size_t(i)] = Series<C>::from_coefficients(c[std::size_t(i)]);
    const Series<C> t = Series<C>::variable(t0);
    f(t, x, dx);
    for (int i = 0; i < N; ++i) {
      C next = dx[std::size_t(i)][k] / lit<C>(double(k + 1));
      if (k + 1 == wrong_coefficient_hook) next = next * lit<C>(1.0 + 0x1p-10);
      c[std::size_t(i)].push_back(next);
    }
  }
  return c;
}

/// The enclosure of the solution set after a step, and what a caller may ask of it.
template <int N>
struct LohnerSet {
  std::array<double, N> center{};
  Eigen::Matrix<double, N, N> A = Eigen::Matrix<double, N, N>::Identity();
  IVec<N> r{};
  IVec<N> hull{};
  static LohnerSet from_box(const IVec<N>& box) {
    LohnerSet s;
    for (int i = 0; i < N; ++i) {
      s.center[std::size_t(i)] = mid(box[std::size_t(i)]);
      s.r[std::size_t(i)] = box[std::size_t(i)] - Interval(s.center[std::size_t(i)]);
    }
    s.hull = box;
    return s;
  }
  double max_width() const {
    double w = 0;
    for (const Interval& x : hull) w = std::max(w, width(x));
    return w;
  }
};

/// One step's enclosures: `end` at t1 = t0 + h, `tube` over [t0, t1].
template <int N>
struct StepEnclosure {
  double t0 = 0, t1 = 0;
  IVec<N> tube{}, end{};
};

/// Why a step could not be made (the run ends there, with this reason stated).
struct StepFailure {
  std::string reason;
};

namespace detail {

template <int N>
using IMat = Eigen::Matrix<Interval, N, N>;

template <int N>
IMat<N> to_interval(const Eigen::Matrix<double, N, N>& m) {
  IMat<N> r;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) r(i, j) = Interval(m(i, j));
  return r;
}

template <int N>
IVec<N> mat_vec(const IMat<N>& m, const IVec<N>& v) {
  IVec<N> r;
  for (int i = 0; i < N; ++i) {
    Interval s(0.0);
    for (int j = 0; j < N; ++j) s += m(i, j) * v[std::size_t(j)];
    r[std::size_t(i)] = s;
  }
  return r;
}

template <int N>
IMat<N> mat_mat(const IMat<N>& a, const IMat<N>& b) {
  IMat<N> r;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) {
      Interval s(0.0);
      for (int k = 0; k < N; ++k) s += a(i, k) * b(k, j);
      r(i, j) = s;
    }
  return r;
}

/// An enclosure of Q⁻¹ for a nearly orthogonal Q: with P = Qᵀ and E = I − P Q, ‖E‖∞ < 1 gives
/// Q⁻¹ = (I − E)⁻¹ P and ‖Q⁻¹ − P‖∞ ≤ ‖E‖∞ ‖P‖∞ / (1 − ‖E‖∞), which bounds every entry.
template <int N>
std::optional<IMat<N>> inverse_enclosure(const Eigen::Matrix<double, N, N>& q) {
  const IMat<N> Q = to_interval<N>(q), P = to_interval<N>(q.transpose());
  const IMat<N> PQ = mat_mat<N>(P, Q);
  Interval e_norm(0.0), p_norm(0.0);
  for (int i = 0; i < N; ++i) {
    Interval se(0.0), sp(0.0);
    for (int j = 0; j < N; ++j) {
      se += abs((i == j ? Interval(1.0) : Interval(0.0)) - PQ(i, j));
      sp += abs(P(i, j));
    }
    e_norm = Interval(std::max(e_norm.upper(), se.upper()));
    p_norm = Interval(std::max(p_norm.upper(), sp.upper()));
  }
  if (!(e_norm.upper() < 0.5)) return std::nullopt;
  const double d = (e_norm * p_norm / (Interval(1.0) - e_norm)).upper();
  IMat<N> r = P;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) r(i, j) += Interval(-d, d);
  return r;
}

}  // namespace detail

/// One validated step from (t0, set) to some t1 ≤ t_limit (a breakpoint, t_end; t1 = t_limit
/// exactly when the step reaches it): on success the set is advanced and the step's enclosures
/// returned; on failure the set is unchanged. The step's length is the exact real t1 − t0,
/// enclosed by Interval(t1) − Interval(t0), so no rounding of t0 + h enters the enclosure.
template <int N, typename F>
std::variant<StepEnclosure<N>, StepFailure> lohner_step(const F& f, double t0, double t_limit,
                                                        LohnerSet<N>& set, const Options& o) {
  using AD = skateproof::AD<N, Interval>;
  const int K = o.order;
  // Point coefficients (from x̂) choose h: the last terms of size tol.
  std::array<Interval, N> xc;
  for (int i = 0; i < N; ++i) xc[std::size_t(i)] = Interval(set.center[std::size_t(i)]);
  const auto cp = solution_coefficients<N, Interval>(f, Interval(t0), xc, K);
  double h = std::min(o.h_max, t_limit - t0);
  for (int k : {K - 1, K}) {
    double m = 0;
    for (const auto& c : cp)
      m = std::max(
          m, std::max(std::fabs(c[std::size_t(k)].lower()), std::fabs(c[std::size_t(k)].upper())));
    if (m > 0) h = std::min(h, 0.8 * std::pow(o.tol / m, 1.0 / k));
  }
  if (!(h > 0)) return StepFailure{"no step size (non-finite Taylor coefficients)"};
  // 1. A-priori enclosure by first-order Picard iteration, halving h until it holds.
  IVec<N> B{};
  bool found = false;
  double t1 = t0;
  const auto end_of = [&](double hh) { return t0 + hh >= t_limit ? t_limit : t0 + hh; };
  for (int attempt = 0; attempt < o.apriori_tries && !found; ++attempt, h *= 0.5) {
    if (h < o.h_min) break;
    t1 = end_of(h);
    const Interval T(t0, t1);
    const Interval H(0.0, (Interval(t1) - Interval(t0)).upper());
    IVec<N> fx;
    f(T, set.hull, fx);
    for (int i = 0; i < N; ++i) {
      const Interval b = set.hull[std::size_t(i)] + H * fx[std::size_t(i)];
      const double w = width(b) * 0.1 + 1e-12 * (1 + std::fabs(mid(b)));
      B[std::size_t(i)] = Interval(b.lower() - w, b.upper() + w);
    }
    for (int it = 0; it < 4 && !found; ++it) {
      f(T, B, fx);
      bool inside = true;
      IVec<N> nb;
      for (int i = 0; i < N; ++i) {
        nb[std::size_t(i)] = set.hull[std::size_t(i)] + H * fx[std::size_t(i)];
        inside = inside && subset_of(nb[std::size_t(i)], B[std::size_t(i)]);
      }
      if (inside) {
        found = true;
        break;
      }
      for (int i = 0; i < N; ++i) {  // widen to what the iteration asks for, and a bit
        Interval u;
        hull_of(nb[std::size_t(i)], B[std::size_t(i)], &u);
        const double w = width(u) * 0.1;
        B[std::size_t(i)] = Interval(u.lower() - w, u.upper() + w);
      }
    }
    if (found) break;
  }
  if (!found) return StepFailure{"no a-priori enclosure down to step " + std::to_string(h)};
  if (!(t1 > t0)) return StepFailure{"step below the resolution of t"};
  const Interval Hp = Interval(t1) - Interval(t0);  // the exact length, enclosed
  const Interval H(0.0, Hp.upper()), T(t0, t1);
  // 2. Remainder coefficient over [t0, t0 + h] × B.
  const auto cr = solution_coefficients<N, Interval>(f, T, B, K);
  // 3. Taylor map at x̂ and its Jacobian over the hull.
  std::array<AD, N> xa;
  for (int i = 0; i < N; ++i)
    xa[std::size_t(i)] = ad_variable<N, Interval>(set.hull[std::size_t(i)], i);
  const auto ca = solution_coefficients<N, AD>(f, ad_constant<N, Interval>(Interval(t0)), xa, K);
  IVec<N> z, tube_taylor;
  detail::IMat<N> J;
  Interval hk_rem(1.0);
  for (int k = 0; k < K; ++k) hk_rem *= Hp;
  Interval Hk_rem(1.0);  // [0, h]^K
  for (int k = 0; k < K; ++k) Hk_rem *= H;
  for (int i = 0; i < N; ++i) {
    const auto& c = cp[std::size_t(i)];
    Interval s = cr[std::size_t(i)][std::size_t(K)] * hk_rem,
             st = cr[std::size_t(i)][std::size_t(K)] * Hk_rem;
    Interval pt(0.0), ptt(0.0);
    for (int k = K - 1; k >= 0; --k) {
      pt = pt * Hp + c[std::size_t(k)];
      ptt = ptt * H + ca[std::size_t(i)][std::size_t(k)].value();
    }
    z[std::size_t(i)] = pt + s;
    tube_taylor[std::size_t(i)] = ptt + st;
    for (int j = 0; j < N; ++j) {
      Interval d(0.0);
      for (int k = K - 1; k >= 0; --k)
        d = d * Hp + ca[std::size_t(i)][std::size_t(k)].derivatives()(j);
      J(i, j) = d;
    }
  }
  // 4. Lohner's QR wrapping control.
  const detail::IMat<N> M = detail::mat_mat<N>(J, detail::to_interval<N>(set.A));
  Eigen::Matrix<double, N, N> Mm;
  bool any_width = false;
  for (int j = 0; j < N; ++j) any_width = any_width || rad(set.r[std::size_t(j)]) > 0;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j)
      Mm(i, j) = mid(M(i, j)) * (any_width ? rad(set.r[std::size_t(j)]) : 1.0);
  Eigen::ColPivHouseholderQR<Eigen::Matrix<double, N, N>> qr(Mm);
  Eigen::Matrix<double, N, N> Q = qr.householderQ();
  std::optional<detail::IMat<N>> Qinv = detail::inverse_enclosure<N>(Q);
  if (!Qinv) {  // Q far from orthogonal (cannot happen for Householder): the identity
    Q.setIdentity();
    Qinv = detail::to_interval<N>(Q);
  }
  LohnerSet<N> next;
  IVec<N> zc;
  for (int i = 0; i < N; ++i) {
    next.center[std::size_t(i)] = mid(z[std::size_t(i)]);
    zc[std::size_t(i)] = z[std::size_t(i)] - Interval(next.center[std::size_t(i)]);
  }
  const IVec<N> Mr = detail::mat_vec<N>(M, set.r);
  const IVec<N> r1 = detail::mat_vec<N>(detail::mat_mat<N>(*Qinv, M), set.r);
  const IVec<N> r2 = detail::mat_vec<N>(*Qinv, zc);
  next.A = Q;
  for (int i = 0; i < N; ++i) next.r[std::size_t(i)] = r1[std::size_t(i)] + r2[std::size_t(i)];
  const IVec<N> via_q = detail::mat_vec<N>(detail::to_interval<N>(Q), next.r);
  StepEnclosure<N> e;
  e.t0 = t0;
  e.t1 = t1;
  for (int i = 0; i < N; ++i) {
    const Interval direct = z[std::size_t(i)] + Mr[std::size_t(i)];
    next.hull[std::size_t(i)] =
        intersect_or(direct, Interval(next.center[std::size_t(i)]) + via_q[std::size_t(i)]);
    e.end[std::size_t(i)] = next.hull[std::size_t(i)];
    e.tube[std::size_t(i)] = intersect_or(B[std::size_t(i)], tube_taylor[std::size_t(i)]);
  }
  set = next;
  return e;
}

/// What integrate() did.
template <int N>
struct Run {
  std::vector<StepEnclosure<N>> steps;
  LohnerSet<N> final;
  double t_reached = 0;
  bool complete = false;
  std::string stop_reason;  // empty when complete
};

/// Integrates from (t0, set) to t1 with steps that end exactly at each breakpoint in (t0, t1)
/// (where the caller's vector field may change: `f_at(t_mid)` gives the field of the segment
/// containing t_mid). Stops at the first failed step with its reason.
template <int N, typename FieldAt>
Run<N> integrate(const FieldAt& f_at, double t0, double t1, LohnerSet<N> set, const Options& o,
                 std::vector<double> breakpoints = {},
                 const std::function<void(const StepEnclosure<N>&)>& on_step = {}) {
  Run<N> run;
  breakpoints.push_back(t1);
  std::sort(breakpoints.begin(), breakpoints.end());
  double t = t0;
  for (double b : breakpoints) {
    if (b <= t) continue;
    if (b > t1) break;
    while (t < b) {
      if (long(run.steps.size()) >= o.max_steps) {
        run.stop_reason = "step budget reached";
        run.final = set;
        run.t_reached = t;
        return run;
      }
      const auto& f = f_at(0.5 * (t + b));
      std::variant<StepEnclosure<N>, StepFailure> s;
      try {
        s = lohner_step<N>(f, t, b, set, o);
      } catch (const std::exception& e) {  // a NaN bound or an empty interval
        s = StepFailure{std::string("interval evaluation failed: ") + e.what()};
      }
      if (auto* fail = std::get_if<StepFailure>(&s)) {
        run.stop_reason = fail->reason;
        run.final = set;
        run.t_reached = t;
        return run;
      }
      const StepEnclosure<N> e = std::get<StepEnclosure<N>>(s);
      t = e.t1;
      if (on_step) on_step(e);
      run.steps.push_back(e);
    }
  }
  run.final = set;
  run.t_reached = t;
  run.complete = true;
  return run;
}

}  // namespace skateproof::validated
