#pragma once
/// The enclosure forms of the branch and bound (search.hpp), one function each. A form takes a
/// box and returns a proven lower bound of F on it (per component of F), the dimension to split
/// next, and logs the rigorous point values it computed (which give the search its U).
///
/// All of them run inside the caller's UpwardRoundingScope (interval.hpp): their interval
/// operations need no mode switch, and the doubles they compute (centres, split choices) are
/// heuristics whose rounding does not matter; every bound is an Interval.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <tuple>
#include <type_traits>

#include "skateproof/bnb/cells.hpp"
#include "skateproof/scalar/autodiff.hpp"
#include "skateproof/scalar/interval.hpp"
#include "skateproof/scalar/interval_eigen.hpp"

namespace skateproof::bnb {

/// The number of components K of F's value (1, or K for std::array<T, K>).
template <int D, typename F>
inline constexpr std::size_t kComponents = std::tuple_size_v<
    std::decay_t<decltype(components(std::declval<const F&>()(std::array<Interval, D>{})))>>;

/// A box under evaluation: the enclosures of a cell's extents and their midpoints.
template <int D>
struct Box {
  std::array<Interval, D> x;
  std::array<double, D> m;
};

/// The box of cell c of dom.
template <int D>
Box<D> box_of(const BoxDomain<D>& dom, const Cell<D>& c) {
  Box<D> b;
  for (int d = 0; d < D; ++d) {
    b.x[d] = dom.extent(c, d);
    b.m[d] = median(b.x[d]);
  }
  return b;
}

/// A rigorous value of min_k F_k at the point q: min_k F_k(q) ∈ [lo, up].
template <int D>
struct PointValue {
  std::array<double, D> q;
  double lo, up;
};

/// The point values one box evaluation computed, in the order computed (at most 2K: the
/// centre, and one face centre per component for kTaylor2).
template <int D, std::size_t K>
struct PointLog {
  std::array<PointValue<D>, 2 * K> pts;
  int n = 0;
};

/// F evaluated rigorously at the point q (each component), logged as min_k F_k(q).
template <int D, std::size_t K, typename F>
auto value_at(const F& fn, const std::array<double, D>& q, PointLog<D, K>& log) {
  std::array<Interval, D> qi;
  for (int d = 0; d < D; ++d) qi[d] = Interval(q[d]);
  const auto fq = components(fn(qi));
  // min_k F_k(q) ∈ [min_k lo_k, min_k up_k].
  double lo = fq[0].lower(), up = fq[0].upper();
  for (std::size_t k = 1; k < K; ++k)
    lo = std::min(lo, fq[k].lower()), up = std::min(up, fq[k].upper());
  log.pts[log.n++] = PointValue<D>{q, lo, up};
  return fq;
}

/// A proven lower bound of min_k F_k on a box, and the dimension to split.
struct Enclosure {
  double lower;
  int split;
};

/// Per-component lower bounds and split choices.
template <std::size_t K>
struct Bounds {
  std::array<double, K> lower;
  std::array<int, K> split;
};

/// Natural extension F(X): the bound min_k F_k(X); split the widest dimension. Logs F at the
/// midpoint.
template <int D, std::size_t K, typename F>
Enclosure natural_form(const F& fn, const Box<D>& b, PointLog<D, K>& log) {
  const auto v = components(fn(b.x));
  double lower = v[0].lower();
  for (std::size_t k = 1; k < K; ++k) lower = std::min(lower, v[k].lower());
  value_at<D, K>(fn, b.m, log);
  int split = 0;
  double best = -1;
  for (int d = 0; d < D; ++d)
    if (width(b.x[d]) > best) best = width(b.x[d]), split = d;
  return {lower, split};
}

/// One autodiff-over-interval evaluation on the box: per component, the value part is the
/// natural extension F_k(X), the derivative part encloses ∇F_k(X).
template <int D, typename F>
auto gradient_enclosure(const F& fn, const Box<D>& b) {
  std::array<AD<D, Interval>, D> xa;
  for (int d = 0; d < D; ++d) xa[d] = ad_variable<D, Interval>(b.x[d], d);
  return components(fn(xa));
}

/// Baumann's centre c_d = (g⁺ lo − g⁻ hi)/(g⁺ − g⁻), g = ∂F/∂x_d over X, which maximises the
/// mean-value form's lower bound; it is the low (high) end of the box where F is certainly
/// increasing (decreasing) in x_d, so a minimum on the boundary of the domain converges
/// quadratically too. One centre for all components (one rigorous point evaluation gives every
/// F_k(c)): Baumann's for the component whose natural bound is lowest, the one that decides.
template <int D, typename G>
std::array<double, D> baumann_centre(const G& grad, const Box<D>& b) {
  std::size_t kc = 0;
  for (std::size_t k = 1; k < grad.size(); ++k)
    if (grad[k].value().lower() < grad[kc].value().lower()) kc = k;
  std::array<double, D> ctr = b.m;
  for (int d = 0; d < D; ++d) {
    const Interval& g = grad[kc].derivatives()(d);
    const double lo = b.x[d].lower(), hi = b.x[d].upper();
    if (g.lower() >= 0) {
      ctr[d] = lo;
    } else if (g.upper() <= 0) {
      ctr[d] = hi;
    } else {
      const double cd = (g.upper() * lo - g.lower() * hi) / (g.upper() - g.lower());
      ctr[d] = std::isfinite(cd) ? std::clamp(cd, lo, hi) : b.m[d];
    }
  }
  return ctr;
}

/// Mean-value form F_k(c) + ∇F_k(X)·(X − c) per component, with F(c) = f_ctr rigorous at the
/// centre c; with `and_natural`, intersected with the natural extension F_k(X) (both are
/// proven). Splits where the form loses most, |∂F/∂x_d|·width_d, or where a derivative is
/// unbounded the dimension widest relative to the domain.
template <int D, typename G, typename V>
auto mean_value_form(const G& grad, const Box<D>& b, const std::array<double, D>& ctr,
                     const V& f_ctr, const BoxDomain<D>& dom, bool and_natural) {
  constexpr std::size_t K = std::tuple_size_v<G>;
  Bounds<K> out;
  for (std::size_t k = 0; k < K; ++k) {
    Interval mv = f_ctr[k];
    double best = -1;
    bool finite = true;
    int sp = 0;
    for (int d = 0; d < D; ++d) {
      const Interval term = grad[k].derivatives()(d) * (b.x[d] - Interval(ctr[d]));
      mv += term;
      finite = finite && std::isfinite(width(term));
      if (width(term) > best) best = width(term), sp = d;
    }
    if (!finite) {
      best = -1;
      for (int d = 0; d < D; ++d) {
        const double rel = width(b.x[d]) / std::max(width(dom.axis[d].hi - dom.axis[d].lo), 1e-300);
        if (rel > best) best = rel, sp = d;
      }
    }
    out.lower[k] = mv.lower();
    if (and_natural) out.lower[k] = std::max(out.lower[k], grad[k].value().lower());
    out.split[k] = sp;
  }
  return out;
}

/// Second-order Taylor form on the face where F is monotone, for each component whose bound
/// is below `target` (improving `bounds` where it does better). Where ∂F/∂x_d has a certain
/// sign on X, min_X F lies on the face x_d = lo_d (or hi_d): that dimension collapses to the
/// face (sound: F is monotone there). On the reduced box X', with c its midpoint:
///   F(X') ⊆ F(c) + ∇F(c)·(X' − c) + ½ (X' − c)ᵀ ∇²F(X) (X' − c),
/// with F(c), ∇F(c) rigorous at the point and ∇²F(X) from nested autodiff over the box.
/// Logs F at each face centre.
template <int D, std::size_t K, typename F, typename G>
void taylor2_face_form(const F& fn, const Box<D>& b, const G& grad, double target,
                       Bounds<K>& bounds, PointLog<D, K>& log) {
  using ADI = AD<D, Interval>;
  using AD2 = Eigen::AutoDiffScalar<Eigen::Matrix<ADI, D, 1>>;  // second derivatives
  std::array<AD2, D> x2;
  for (int d = 0; d < D; ++d) {
    Eigen::Matrix<ADI, D, 1> der;
    for (int k = 0; k < D; ++k) der(k) = ad_constant<D, Interval>(Interval(k == d ? 1.0 : 0.0));
    x2[d] = AD2(ad_variable<D, Interval>(b.x[d], d), der);
  }
  std::optional<std::decay_t<decltype(components(fn(x2)))>> f2_all;
  for (std::size_t k = 0; k < K; ++k) {
    if (bounds.lower[k] >= target) continue;
    if (!f2_all) f2_all = components(fn(x2));
    const AD2& f2 = (*f2_all)[k];
    std::array<Interval, D> xr = b.x;
    std::array<double, D> cr;
    for (int d = 0; d < D; ++d) {
      const Interval& g = grad[k].derivatives()(d);
      if (g.lower() >= 0)
        xr[d] = Interval(b.x[d].lower());
      else if (g.upper() <= 0)
        xr[d] = Interval(b.x[d].upper());
      cr[d] = median(xr[d]);
    }
    std::array<ADI, D> ca;
    for (int d = 0; d < D; ++d) ca[d] = ad_variable<D, Interval>(Interval(cr[d]), d);
    const ADI fc = components(fn(ca))[k];
    value_at<D, K>(fn, cr, log);
    Interval t2 = fc.value();
    std::array<Interval, D> dx;
    for (int d = 0; d < D; ++d) {
      dx[d] = xr[d] - Interval(cr[d]);
      t2 += fc.derivatives()(d) * dx[d];
    }
    double best2 = -1;
    int split2 = bounds.split[k];
    for (int i = 0; i < D; ++i) {
      const Interval hii = f2.derivatives()(i).derivatives()(i);
      Interval row = Interval(0.5) * hii * sqr(dx[i]);
      for (int j = i + 1; j < D; ++j) row += f2.derivatives()(i).derivatives()(j) * dx[i] * dx[j];
      t2 += row;
      // Split the dimension whose Hessian row loses most (by width of x_i's terms).
      const double wi = width(f2.derivatives()(i).derivatives()(i)) * width(b.x[i]) * width(b.x[i]);
      if (wi > best2) best2 = wi, split2 = i;
    }
    if (t2.lower() > bounds.lower[k]) bounds.lower[k] = t2.lower(), bounds.split[k] = split2;
  }
}

/// The box's bound on min_k F_k: the weakest component's, split where it loses most.
template <std::size_t K>
Enclosure weakest(const Bounds<K>& bounds) {
  std::size_t kmin = 0;
  for (std::size_t k = 1; k < K; ++k)
    if (bounds.lower[k] < bounds.lower[kmin]) kmin = k;
  return {bounds.lower[kmin], bounds.split[kmin]};
}

/// The form `form` on the box b of cell-domain dom: natural (F(X)); mean-value at the
/// midpoint; kBest, the natural extension ∩ the mean-value form at Baumann's centre; kTaylor2,
/// kBest then the face Taylor form for components below `target`.
template <int D, std::size_t K, typename F>
Enclosure enclose(const F& fn, Form form, const Box<D>& b, const BoxDomain<D>& dom, double target,
                  PointLog<D, K>& log) {
  if (form == Form::kNatural) return natural_form<D, K>(fn, b, log);
  const auto grad = gradient_enclosure<D>(fn, b);
  const std::array<double, D> ctr = form == Form::kMeanValue ? b.m : baumann_centre<D>(grad, b);
  const auto f_ctr = value_at<D, K>(fn, ctr, log);
  Bounds<K> bounds = mean_value_form<D>(grad, b, ctr, f_ctr, dom, form != Form::kMeanValue);
  if (form == Form::kTaylor2) taylor2_face_form<D, K>(fn, b, grad, target, bounds, log);
  return weakest(bounds);
}

}  // namespace skateproof::bnb
