#pragma once
/// Validated integration of x' = f(t, x) (N states): an interval Taylor method with Lohner's QR
/// wrapping control (R. Lohner 1987; N. Nedialkov, K. Jackson, G. Corliss 1999; the design of
/// kv's ode-lohner.hpp and CAPD's C0 solvers, written anew on the project's interval layer).
///
/// The vector field is written ONCE, as a functor templated on the scalar,
///   template <class T> void operator()(const T& t, const std::array<T, N>& x,
///                                      std::array<T, N>& dx) const;
/// recorded once per segment on TapeVar (scalar/tape.hpp) and replayed in Taylor arithmetic on
/// Interval (a-priori enclosure, Taylor coefficients and remainder) and AD<N, Interval> (the
/// Jacobian of the step map). solution_coefficients below is the same on Series<C>, kept as the
/// tape's reference in tests.
///
/// The set. After each step the solutions from the initial set lie in
///   { x̂ + A r : r ∈ r̲ } ∩ hull,
/// x̂ a double point, A a double matrix (the last Q), r̲ an interval vector. One step of size h:
///  1. a-priori enclosure B with hull + [0, h] f([t, t+h], B) ⊆ B: by Picard–Lindelöf every
///     solution from hull exists on [t, t+h] and stays in B;
///  2. the Taylor polynomial T(x) = Σ_{k<K} c_k(t, x) h^k of the solution, and its Lagrange
///     remainder, componentwise h^K c_K(ξ, x(ξ)) ∈ h^K c_K([t, t+h], B);
///  3. by the mean value theorem on φ_h over hull, for x = x̂ + A r:
///     φ_h(x) ∈ z + (J A) r̲, z = T(x̂) + h^K c_K([t, t+h], B), J ∋ ∂φ_h/∂x(hull) (see
///     lohner_step_tape);
///  4. Lohner: x̂' = mid z, A' = Q of a column-pivoted QR of mid(J A) diag(rad r̲), block by
///     block over the strongly connected components of J's dependencies (block_qr_frame),
///     r̲' = (A'⁻¹ J A) r̲ + A'⁻¹ (z − x̂'), with A'⁻¹ enclosed rigorously (Neumann series
///     bound on I − Aᵀ A), and hull' = (z + J A r̲) ∩ (x̂' + A' r̲').
/// Every operation on enclosures is an Interval operation (directed rounding, elementary
/// functions proven against MPFR); doubles only choose x̂, A and h, which need no proof.
#include <Eigen/Core>
#include <Eigen/QR>
#include <algorithm>
#include <cstdio>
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
#include "skateproof/scalar/tape.hpp"
#include "skateproof/scalar/taylor.hpp"

namespace skateproof::validated {

template <int N>
using IVec = std::array<Interval, N>;

/// Test hook (the must-fail test): when ≥ 1, the Taylor coefficient of this order of every
/// solution is multiplied by 1 + 2⁻¹⁰, a deliberately wrong coefficient that a containment test
/// must catch. Never set outside tests.
inline thread_local int wrong_coefficient_hook = 0;

/// How the Jacobian of the step map over the hull is enclosed (lohner_step_tape): kTaylor, the
/// Taylor polynomial of the variational equation to order p = jacobian_order from the AD
/// coefficients over the hull, with its Lagrange remainder over the a-priori box (width
/// O(h^{p+1}) relative per step); kFirstOrder, p = 0: I + h Df(B) W (width O(h), so the set's
/// width grows faster).
enum class Jacobian { kTaylor, kFirstOrder };

struct Options {
  int order = 14;  // K: Taylor terms 0..K−1, remainder of order K
  Jacobian jacobian = Jacobian::kTaylor;
  /// p of kTaylor, clamped to [0, K − 1] (< 0: K − 1): J's width is O(h^{p+1}) relative per
  /// step (lohner_step_tape); a smaller p costs less (the AD replays are O(p²)).
  int jacobian_order = -1;
  double tol = 1e-14;  // per-step size of the last Taylor term (chooses h)
  double rem_factor =
      10;  // h shrinks until the remainder term over the a-priori box is ≤ this × tol
  double h_max = 0.25;         // largest step
  double h_min = 1e-9;         // smaller: the run stops (no a-priori enclosure found)
  int apriori_tries = 12;      // halvings of h before giving up
  int apriori_iterations = 8;  // Picard iterations per try (4 stalled on a campaign run)
  long max_steps = 1000000;
  bool keep_steps = true;  // Run::steps holds every step (false: only the callback sees them)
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
  double h_last = 0;  // the last step's length (a heuristic for the next one; 0: none)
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
  double h_taylor = 0;  // the step the Taylor terms asked for (t1 − t0 is smaller when the
                        // a-priori enclosure needed halvings, or at a breakpoint)
  /// Dense output: per state, the Taylor coefficients c_0..c_{K−1} from the hull and the
  /// remainder coefficient c_K over [t0, t1] × B, so that every solution at t ∈ [t0, t1] lies in
  /// Σ_{k<K} c_k τ^k + c_K τ^K, τ = t − t0 (at(t)).
  std::array<std::vector<Interval>, N> coefficients{};
  IVec<N> at(double t) const { return over(t, t); }
  /// Every solution at t ∈ [ta, tb] ⊆ [t0, t1]: the dense output by Horner on the interval
  /// τ = [ta − t0, tb − t0] (an enclosure of the polynomial's range; c_K is the remainder
  /// coefficient over the whole step), intersected with the tube.
  IVec<N> over(double ta, double tb) const {
    const double lo = (Interval(ta) - Interval(t0)).lower();
    const double hi = (Interval(tb) - Interval(t0)).upper();
    const Interval tau(std::max(0.0, lo), std::max(0.0, hi));
    IVec<N> r;
    for (int i = 0; i < N; ++i) {
      const auto& c = coefficients[std::size_t(i)];
      Interval p = c.back();  // c_K τ^K + ... by Horner
      for (int k = int(c.size()) - 2; k >= 0; --k) p = p * tau + c[std::size_t(k)];
      r[std::size_t(i)] = intersect_or(p, tube[std::size_t(i)]);
    }
    return r;
  }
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

/// An enclosure of Q⁻¹ for a nearly orthogonal Q: with P = Qᵀ and E = I − P Q, ‖E‖∞ < 1/2
/// gives Q⁻¹ = (I − E)⁻¹ P and ‖Q⁻¹ − P‖∞ ≤ ‖E‖∞ ‖P‖∞ / (1 − ‖E‖∞), which bounds every entry.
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

/// Lohner's frame for the next step, block by block: the strongly connected components of
/// J's dependency graph (i depends on j when J(i, j) is not exactly 0), each with the Q of a
/// column-pivoted QR of its diagonal block of m = mid(J A) diag(rad r̲). A state group that no
/// other state feeds (the reference, the η̄ filter) then keeps its own frame: one Q over all
/// states mixes the wide states' box into theirs, where the flow never puts it (their f is
/// exact). Any invertible frame is sound; this one is orthogonal, and block-diagonal in the
/// blocks' order. Since A is block-diagonal too, J A is block-triangular: a block's r̲ receives
/// only what the blocks it depends on put into it.
template <int N>
Eigen::Matrix<double, N, N> block_qr_frame(const IMat<N>& J, const Eigen::Matrix<double, N, N>& m) {
  std::array<std::array<bool, N>, N> reach{};
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j)
      reach[std::size_t(i)][std::size_t(j)] =
          i == j || !(J(i, j).lower() == 0 && J(i, j).upper() == 0);
  for (int k = 0; k < N; ++k)  // Warshall's transitive closure
    for (int i = 0; i < N; ++i)
      if (reach[std::size_t(i)][std::size_t(k)])
        for (int j = 0; j < N; ++j)
          reach[std::size_t(i)][std::size_t(j)] =
              reach[std::size_t(i)][std::size_t(j)] || reach[std::size_t(k)][std::size_t(j)];
  Eigen::Matrix<double, N, N> q = Eigen::Matrix<double, N, N>::Zero();
  std::array<bool, N> done{};
  for (int i = 0; i < N; ++i) {
    if (done[std::size_t(i)]) continue;
    std::vector<int> s;
    for (int j = i; j < N; ++j)
      if (reach[std::size_t(i)][std::size_t(j)] && reach[std::size_t(j)][std::size_t(i)]) {
        s.push_back(j);
        done[std::size_t(j)] = true;
      }
    const int n = int(s.size());
    Eigen::MatrixXd b(n, n);
    for (int a = 0; a < n; ++a)
      for (int c = 0; c < n; ++c) b(a, c) = m(s[std::size_t(a)], s[std::size_t(c)]);
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(b);
    const Eigen::MatrixXd qb = qr.householderQ();
    for (int a = 0; a < n; ++a)
      for (int c = 0; c < n; ++c) q(s[std::size_t(a)], s[std::size_t(c)]) = qb(a, c);
  }
  return q;
}

}  // namespace detail

/// The step that point Taylor coefficients c_0..c_K (per state, from x̂) ask for, at most h: the
/// last two terms of size tol, h = 0.8 (tol / max_i |c_k,i|)^{1/k} for k = K − 1, K (step 1 of
/// lohner_step_tape, before the tests over the a-priori box; bench_bursts counts the steps of
/// this rule alone). A choice of h, which needs no proof; an infinite coefficient gives 0, which
/// the caller refuses.
inline double series_step(const std::vector<std::vector<Interval>>& cp, int K, double tol,
                          double h) {
  for (int k : {K - 1, K}) {
    double m = 0;
    for (const auto& c : cp) m = std::max(m, mag(c[std::size_t(k)]));
    if (m > 0) h = std::min(h, 0.8 * std::pow(tol / m, 1.0 / k));
  }
  return h;
}

/// One validated step from (t0, set) to some t1 ≤ t_limit (a breakpoint, t_end; t1 = t_limit
/// exactly when the step reaches it), the vector field given by its tape (scalar/tape.hpp): on
/// success the set is advanced and the step's enclosures returned; on failure the set is
/// unchanged. The step's length is the exact real t1 − t0, enclosed by Interval(t1) −
/// Interval(t0), so no rounding of t0 + h enters the enclosure.
///
/// The Jacobian J ∋ ∂φ_h/∂x over the hull, with V(s) = ∂φ_s/∂x (V' = Df V, V(0) = I) and p the
/// Jacobian order: V(h) = Σ_{k ≤ p} V_k h^k + V_{p+1}(ξ) h^{p+1} entrywise (Lagrange), where
/// V_k = ∂c_k/∂x (t0, x), x ∈ hull, and, since φ_{ξ+s} = φ^ξ_s ∘ φ_ξ (φ^ξ the flow from time
/// ξ), V_{p+1}(ξ) = ∂c_{p+1}/∂y (ξ, y) V(ξ) with ξ ∈ [t0, t1], y = φ_ξ(x) ∈ B and V(ξ) ∈ W,
/// W ⊇ V([0, h]) by Picard on the variational equation (I + [0, h] Df(B) W ⊆ W). So
///   J = Σ_{k ≤ p} ∂c_k/∂x(t0, hull) h^k + h^{p+1} ∂c_{p+1}/∂y([t0, t1], B) W,
/// whose width is O(h^{p+1}) relative: p = 0 is the first-order enclosure I + h Df(B) W.
template <int N>
std::variant<StepEnclosure<N>, StepFailure> lohner_step_tape(const Tape& tape, double t0,
                                                             double t_limit, LohnerSet<N>& set,
                                                             const Options& o) {
  using Jet = SparseJet<N>;
  const int K = o.order;
  const int p = o.jacobian == Jacobian::kFirstOrder ? 0
                : o.jacobian_order < 0              ? K - 1
                                                    : std::clamp(o.jacobian_order, 0, K - 1);
  const int hook = wrong_coefficient_hook;
  TaylorReplay<Interval> rep(tape);
  TaylorReplay<Jet> rep_ad(tape);
  // Point coefficients (from x̂) choose h: the last terms of size tol.
  std::array<Interval, N> xc;
  for (int i = 0; i < N; ++i) xc[std::size_t(i)] = Interval(set.center[std::size_t(i)]);
  rep.run(Interval(t0), xc, K, hook);
  const auto cp = rep.coefficients();
  double h = series_step(cp, K, o.tol, std::min(o.h_max, t_limit - t0));
  if (!(h > 0)) return StepFailure{"no step size (non-finite Taylor coefficients)"};
  const double h_taylor = h;
  // The remainder over the a-priori box asked for a smaller step last time: start near it.
  if (set.h_last > 0) h = std::min(h, 1.5 * set.h_last);
  // f over (T, X): the tape at order 0, the natural extension intersected with the mean
  // value form at the box's centre (t the (N+1)-th variable). The natural extension of the
  // closed loop overestimates by orders of magnitude on a box swept by a fast state: its width
  // on a box 1e-7 wide was 1e-2, which forced the a-priori step below 1e-5.
  TaylorReplay<SparseJet<N + 1>> rep_box(tape);
  const auto field = [&](const Interval& T, const IVec<N>& X, IVec<N>& fx) {
    std::array<SparseJet<N + 1>, N> xj;
    std::array<Interval, N> xm;
    for (int i = 0; i < N; ++i) {
      xj[std::size_t(i)] = SparseJet<N + 1>::variable(X[std::size_t(i)], i);
      xm[std::size_t(i)] = Interval(mid(X[std::size_t(i)]));
    }
    rep_box.run(SparseJet<N + 1>::variable(T, N), xj, 0);
    const double tm = mid(T);
    rep.run(Interval(tm), xm, 0);
    for (int i = 0; i < N; ++i) {
      const SparseJet<N + 1>& g = rep_box.output(i, 0);
      Interval c = rep.output(i, 0) + g.derivative(N) * (T - Interval(tm));
      for (int j = 0; j < N; ++j)
        if ((g.mask >> j) & 1u) c += g.d[std::size_t(j)] * (X[std::size_t(j)] - xm[std::size_t(j)]);
      fx[std::size_t(i)] = intersect_or(g.value(), c);
    }
  };
  // 1. A-priori enclosure by first-order Picard iteration, halving h until it holds.
  IVec<N> B{};
  double t1 = t0;
  const auto end_of = [&](double hh) { return t0 + hh >= t_limit ? t_limit : t0 + hh; };
  const auto apriori = [&]() {
    for (int attempt = 0; attempt < o.apriori_tries; ++attempt, h *= 0.5) {
      if (h < o.h_min) return false;
      t1 = end_of(h);
      const Interval T(t0, t1);
      const Interval H(0.0, (Interval(t1) - Interval(t0)).upper());
      IVec<N> fx;
      field(T, set.hull, fx);
      bool finite = true;
      for (int i = 0; i < N; ++i) {
        const Interval b = set.hull[std::size_t(i)] + H * fx[std::size_t(i)];
        const double w = width(b) * 0.1 + 1e-12 * (1 + std::fabs(mid(b)));
        B[std::size_t(i)] = Interval(b.lower() - w, b.upper() + w);
        finite = finite && std::isfinite(w);
      }
      for (int it = 0; it < o.apriori_iterations && finite; ++it) {
        field(T, B, fx);
        bool inside = true;
        IVec<N> nb;
        for (int i = 0; i < N; ++i) {
          nb[std::size_t(i)] = set.hull[std::size_t(i)] + H * fx[std::size_t(i)];
          inside = inside && subset_of(nb[std::size_t(i)], B[std::size_t(i)]);
        }
        if (inside) return true;
        for (int i = 0; i < N; ++i) {  // widen to what the iteration asks for, and a bit
          Interval u;
          hull_of(nb[std::size_t(i)], B[std::size_t(i)], &u);
          const double w = width(u) * 0.1;
          B[std::size_t(i)] = Interval(u.lower() - w, u.upper() + w);
          finite = finite && std::isfinite(w);
        }
      }
    }
    return false;
  };
  // 2. Remainder coefficient over [t0, t1] × B. Its size over the box B (every solution's
  //    state over the step) exceeds the point coefficients' by the interval evaluation's
  //    overestimation: h shrinks until the remainder term h^K c_K is ≈ tol too (a choice of
  //    h, which needs no proof; any h gives an enclosure).
  std::vector<Interval> rem(N);
  Interval Hp, H, T, hk_rem, Hk_rem;  // h (enclosed), [0, h], [t0, t1], h^K, [0, h]^K
  // The variational equation over ([t0, t1], B): D = Df(B) (∂c_1/∂y), R = ∂c_{p+1}/∂y (the
  // Jacobian's remainder) and W ⊇ V([0, h]) by Picard, I + [0, h] D W ⊆ W. It fails when h D is
  // not contracting enough: the step then halves, as for the a-priori enclosure.
  std::array<Jet, N> xa;
  detail::IMat<N> R, I, W;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) I(i, j) = Interval(i == j ? 1.0 : 0.0);
  const auto variational = [&]() {
    for (int i = 0; i < N; ++i) xa[std::size_t(i)] = Jet::variable(B[std::size_t(i)], i);
    rep_ad.run(Jet(T), xa, p + 1, hook);
    detail::IMat<N> D;
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) {
        D(i, j) = rep_ad.coefficients()[std::size_t(i)][1].derivative(j);
        R(i, j) = rep_ad.coefficients()[std::size_t(i)][std::size_t(p) + 1].derivative(j);
      }
    W = I;
    for (int it = 0; it < 8; ++it) {
      detail::IMat<N> Wn = detail::mat_mat<N>(D, W);
      bool ok = true;
      for (int i = 0; i < N; ++i)
        for (int j = 0; j < N; ++j) {
          Wn(i, j) = I(i, j) + H * Wn(i, j);
          ok = ok && subset_of(Wn(i, j), W(i, j));
        }
      if (ok) return true;
      for (int i = 0; i < N; ++i)
        for (int j = 0; j < N; ++j) {
          Interval u;
          hull_of(Wn(i, j), W(i, j), &u);
          const double w = width(u) * 0.1 + 1e-15;
          W(i, j) = Interval(u.lower() - w, u.upper() + w);
        }
    }
    return false;
  };
  for (int attempt = 0;; ++attempt) {
    if (!apriori()) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.3g s", h);
      return StepFailure{std::string("no a-priori enclosure down to step ") + buf};
    }
    if (!(t1 > t0)) return StepFailure{"step below the resolution of t"};
    Hp = Interval(t1) - Interval(t0);  // the exact length, enclosed
    H = Interval(0.0, Hp.upper());
    T = Interval(t0, t1);
    rep.run(T, B, K, hook);
    hk_rem = Interval(1.0);
    Hk_rem = Interval(1.0);
    for (int k = 0; k < K; ++k) hk_rem *= Hp, Hk_rem *= H;
    double w_rem = 0;
    for (int i = 0; i < N; ++i) {
      rem[std::size_t(i)] = rep.coefficients()[std::size_t(i)][std::size_t(K)];
      w_rem = std::max(w_rem, mag(rem[std::size_t(i)] * hk_rem));
    }
    if (!std::isfinite(w_rem)) return StepFailure{"non-finite Taylor remainder"};
    if (w_rem <= o.rem_factor * o.tol || attempt >= 4 || t1 - t0 <= o.h_min) {
      if (variational()) break;
      if (t1 - t0 <= o.h_min) return StepFailure{"no enclosure of the variational equation"};
      h = 0.5 * (t1 - t0);
      continue;
    }
    h = (t1 - t0) * std::max(0.1, 0.9 * std::pow(o.tol / w_rem, 1.0 / K));
  }
  // 3. Taylor map at x̂ (with its remainder), its range over the step from the hull, and the
  //    Jacobian J over the hull (above).
  IVec<N> z, tube_taylor = B;
  detail::IMat<N> J;
  std::array<std::vector<Interval>, N> dense;
  for (int i = 0; i < N; ++i) {
    Interval pt(0.0);
    for (int k = K - 1; k >= 0; --k) pt = pt * Hp + cp[std::size_t(i)][std::size_t(k)];
    z[std::size_t(i)] = pt + rem[std::size_t(i)] * hk_rem;
  }
  rep.run(Interval(t0), set.hull, K - 1, hook);
  for (int i = 0; i < N; ++i) {
    const auto& ch = rep.coefficients()[std::size_t(i)];
    Interval ptt(0.0);
    for (int k = K - 1; k >= 0; --k) ptt = ptt * H + ch[std::size_t(k)];
    tube_taylor[std::size_t(i)] = ptt + rem[std::size_t(i)] * Hk_rem;
    dense[std::size_t(i)].assign(ch.begin(), ch.end());
    dense[std::size_t(i)].push_back(rem[std::size_t(i)]);
  }
  {
    const detail::IMat<N> RW = detail::mat_mat<N>(R, W);
    Interval hp1(1.0);
    for (int k = 0; k <= p; ++k) hp1 *= Hp;
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) J(i, j) = hp1 * RW(i, j);
    if (p > 0) {  // Σ_{k ≤ p} ∂c_k/∂x(t0, hull) h^k (k = 0: the identity)
      for (int i = 0; i < N; ++i) xa[std::size_t(i)] = Jet::variable(set.hull[std::size_t(i)], i);
      rep_ad.run(Jet(Interval(t0)), xa, p, hook);
    }
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) {
        Interval d(0.0);
        for (int k = p; k >= 1; --k)
          d = d * Hp + rep_ad.coefficients()[std::size_t(i)][std::size_t(k)].derivative(j);
        J(i, j) += d * Hp + I(i, j);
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
  Eigen::Matrix<double, N, N> Q = detail::block_qr_frame<N>(J, Mm);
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
  e.h_taylor = h_taylor;
  e.coefficients = std::move(dense);
  for (int i = 0; i < N; ++i) {
    const Interval direct = z[std::size_t(i)] + Mr[std::size_t(i)];
    next.hull[std::size_t(i)] =
        intersect_or(direct, Interval(next.center[std::size_t(i)]) + via_q[std::size_t(i)]);
    e.end[std::size_t(i)] = next.hull[std::size_t(i)];
    e.tube[std::size_t(i)] = intersect_or(B[std::size_t(i)], tube_taylor[std::size_t(i)]);
  }
  next.h_last = t1 < t_limit ? t1 - t0 : set.h_last;  // a step cut by a breakpoint says nothing
  set = next;
  return e;
}

/// What integrate() did.
template <int N>
struct Run {
  std::vector<StepEnclosure<N>> steps;  // empty unless Options::keep_steps
  long n_steps = 0;
  LohnerSet<N> final;
  double t_reached = 0;
  bool complete = false;
  std::string stop_reason;     // empty when complete
  std::size_t tape_nodes = 0;  // the largest segment tape's node count
};

/// A check of each step before it is accepted: "" accepts it, a reason rejects it (the run
/// ends before the step, with that reason).
template <int N>
using StepCheck = std::function<std::string(const StepEnclosure<N>&)>;

/// Integrates from (t0, set) to t1 with steps that end exactly at each breakpoint in (t0, t1)
/// (where the caller's vector field may change: `f_at(t_mid)` gives the field of the segment
/// containing t_mid). Stops at the first failed or rejected step with its reason.
template <int N, typename FieldAt>
Run<N> integrate(const FieldAt& f_at, double t0, double t1, LohnerSet<N> set, const Options& o,
                 std::vector<double> breakpoints = {}, const StepCheck<N>& on_step = {}) {
  Run<N> run;
  breakpoints.push_back(t1);
  std::sort(breakpoints.begin(), breakpoints.end());
  double t = t0;
  for (double b : breakpoints) {
    if (b <= t) continue;
    if (b > t1) break;
    std::optional<Tape> tape;  // the segment's field, recorded at its first step
    while (t < b) {
      if (run.n_steps >= o.max_steps) {
        run.stop_reason = "step budget reached";
        run.final = set;
        run.t_reached = t;
        return run;
      }
      const LohnerSet<N> before = set;
      std::variant<StepEnclosure<N>, StepFailure> s;
      try {
        if (!tape) {
          tape = record_field<N>(f_at(0.5 * (t + b)));
          run.tape_nodes = std::max(run.tape_nodes, tape->nodes.size());
        }
        s = lohner_step_tape<N>(*tape, t, b, set, o);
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
      if (on_step) {
        if (std::string why = on_step(e); !why.empty()) {
          run.stop_reason = std::move(why);
          run.final = before;
          run.t_reached = t;
          return run;
        }
      }
      t = e.t1;
      ++run.n_steps;
      if (o.keep_steps) run.steps.push_back(e);
    }
  }
  run.final = set;
  run.t_reached = t;
  run.complete = true;
  return run;
}

}  // namespace skateproof::validated
