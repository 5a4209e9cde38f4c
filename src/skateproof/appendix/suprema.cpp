#include "skateproof/appendix/suprema.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "skateproof/bnb/search.hpp"
#include "skateproof/transverse/case.hpp"
#include "skateproof/transverse/symmetry.hpp"

namespace skateproof::appendix {
namespace {

using bnb::Axis;
using bnb::BoxDomain;
using bnb::EngineOptions;
using bnb::minimize;

constexpr double kInf = std::numeric_limits<double>::infinity();
// δ of root() in the searches: the bounds grow by at most 1e-4 (absolute), far below their
// tolerances, and every derivative stays finite.
constexpr double kDelta = 1e-8;

// The negated pointwise expression (the engine minimises min_k F_k), as up to four branches.
struct NegPointwise {
  Quantity q;
  transverse::FcParams<double> p;
  double sign, floor;
  Mat3<Interval> W;
  Interval w11_inv;
  Vec3<Interval> k_diag;
  ClassConstants k;
  double delta;  // root(): > 0 for the searches, 0 for values at points

  template <typename T>
  std::array<T, 4> operator()(const std::array<T, 3>& x) const {
    return at(transverse::alpha_trig(x[0], x[1]), x[2]);
  }

  // At the trigonometric values of α (shared by the two ends of NegPointwiseEnds) and η̄.
  template <typename T>
  std::array<T, 4> at(const transverse::AlphaTrig<T>& tr, const T& eta) const {
    const transverse::FcParams<T> pt{lit<T>(p.eps1), lit<T>(p.eps2), lit<T>(p.eps3), lit<T>(p.eps4),
                                     lit<T>(p.mu)};
    Mat3<T> w;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) w(i, j) = lit<T>(W(i, j));
    auto all = [](const T& v) { return std::array<T, 4>{-v, -v, -v, -v}; };
    // Each quantity evaluates only what it uses: H̄_g⁻¹ alone, the transverse values alone,
    // or both.
    switch (q) {
      case Quantity::kKappa24: {
        const Mat3<T> inv = hg_inverse(pt, tr, eta, sign, floor);
        const auto b = kappa24_branches(inv, w, lit<T>(w11_inv), delta);
        return {-b[0], -b[1], -b[0], -b[1]};
      }
      case Quantity::kInvHg: {
        const Mat3<T> inv = hg_inverse(pt, tr, eta, sign, floor);
        T s = lit<T>(0);
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) s += sqr(inv(i, j));
        return all(root(s, delta));
      }
      case Quantity::kKappa22:
      case Quantity::kBeta1:
      case Quantity::kBeta0:
      case Quantity::kRho22:
        break;  // below, with H̄_g⁻¹
      default: {
        // f_g, x4* and ∂f_g/∂η̄ only: no derivative in α, no H̄_g⁻¹.
        const transverse::PsiValue<T> tv = psi_value(pt, tr.t, eta);
        switch (q) {
          case Quantity::kSigma1:
            return all(root(sigma1_sq(tv), delta));
          case Quantity::kF12:
            return all(root(T(sqr(tv.f_g(0)) + sqr(tv.f_g(1))), delta));
          case Quantity::kDfDeta:
            return all(root(norm_sq(tv.df_g_deta), delta));
          case Quantity::kX4:
            return all(root(T(sqr(tv.x4_star)), delta));
          case Quantity::kFg:
            return all(root(norm_sq(tv.f_g), delta));
          case Quantity::kQ0:
            return all(q0_bound(tv, k, delta));
          default:
            break;
        }
        return all(lit<T>(0));
      }
    }
    const HgPoint<T> h = hg_point(pt, tr, eta, sign, floor);
    switch (q) {
      case Quantity::kKappa22: {
        const Vec3<T> kd(lit<T>(k_diag(0)), lit<T>(k_diag(1)), lit<T>(k_diag(2)));
        const auto b = kappa22_branches(h, kd, lit<T>(k.M3), delta);
        return {-b[0], -b[1], -b[2], -b[3]};
      }
      case Quantity::kBeta1:
        return all(beta1(h, w, k, delta));
      case Quantity::kBeta0:
        return all(beta0(h, w, k, delta));
      case Quantity::kRho22:
        return all(rho22(h, k, delta));
      default:
        break;  // above
    }
    return all(lit<T>(0));
  }
};

// The η̄-end reduction (proofs/appendix-bounds.md §4, "η̄ at the ends"): for fixed α the
// quantity is the largest of its values at η̄ = −E and η̄ = E, so the search is over α ∈ T²
// only, with both ends in every evaluation (the branches of `f` at the two ends, as the
// engine's min_k of negated values). Valid for:
// - κ(α, η̄) of (24) when (W_g)₁₁(W_g⁻¹)₁₁ ≤ 25: H̄_g⁻¹e3 = (A d^{3/2}, B d, C d)/N(α) with
//   A, B, C functions of α only and d = 1 + w², w = f_c3 + η̄ f_c1 (cofactors of H̄_g's first
//   two rows, (18)–(19), (35)–(37)), and κ is then nondecreasing in d, which is convex in η̄;
// - |f_12| = |(f_c1, f_c4 + η̄ f_c1²/2)|, the norm of an affine function of η̄, hence convex.
struct NegPointwiseEnds {
  NegPointwise f;
  double eta_lo, eta_hi;
  template <typename T>
  std::array<T, 4> operator()(const std::array<T, 2>& a) const {
    const transverse::AlphaTrig<T> tr = transverse::alpha_trig(a[0], a[1]);
    const auto lo = f.at(tr, lit<T>(eta_lo));
    const auto hi = f.at(tr, lit<T>(eta_hi));
    // κ's two branches are slots 0 and 1 (2 and 3 repeat them); |f_12| fills all four.
    return {lo[0], lo[1], hi[0], hi[1]};
  }
};

// (W⁻¹)₁₁ = cofactor₁₁/det W, enclosed.
Interval w11_inverse(const Mat3<double>& W) {
  const auto w = [&](int i, int j) { return Interval(W(i, j)); };
  const Interval cof = w(1, 1) * w(2, 2) - w(1, 2) * w(2, 1);
  const Interval det = w(0, 0) * cof - w(0, 1) * (w(1, 0) * w(2, 2) - w(1, 2) * w(2, 0)) +
                       w(0, 2) * (w(1, 0) * w(2, 1) - w(1, 1) * w(2, 0));
  return cof / det;
}

// A proven lower bound of ‖H̄_g⁻¹‖₂ at a point: |H̄_g⁻¹ v|/|v| for v the top right singular
// vector computed in double (any v gives a lower bound; this one makes it tight).
double inv_norm2_lower(const transverse::FcParams<double>& p, const CaseSpec& c,
                       const std::array<double, 3>& q) {
  const HgPoint<double> hd = hg_point(p, q[0], q[1], q[2], double(c.sign), 0.0);
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(hd.inv, Eigen::ComputeFullV);
  const Eigen::Vector3d v = svd.matrixV().col(0);
  const transverse::FcParams<Interval> pi{Interval(p.eps1), Interval(p.eps2), Interval(p.eps3),
                                          Interval(p.eps4), Interval(p.mu)};
  const HgPoint<Interval> hi =
      hg_point(pi, Interval(q[0]), Interval(q[1]), Interval(q[2]), double(c.sign), c.min_abs_lower);
  Vec3<Interval> w;
  for (int i = 0; i < 3; ++i) {
    w(i) = Interval(0.0);
    for (int j = 0; j < 3; ++j) w(i) += hi.inv(i, j) * Interval(v(j));
  }
  const Interval vn = sqrt(sqr(Interval(v(0))) + sqr(Interval(v(1))) + sqr(Interval(v(2))));
  return (sqrt(norm_sq(w)) / vn).lower();
}

}  // namespace

bool eta_end_reducible(Quantity q, const Mat3<double>& W) {
  if (q == Quantity::kF12) return true;
  if (q != Quantity::kKappa24) return false;
  // d/dt [t⁴ xᵀWx], x = (A t, B, C), t = √d, is 2t³ xᵀ(2W + (e1 e1ᵀW + W e1 e1ᵀ)/2) x, and
  // min over unit y = W^{1/2}x of (e1ᵀW^{-1/2}y)(e1ᵀW^{1/2}y) is (1 − sqrt(W11 (W⁻¹)11))/2:
  // the derivative is ≥ 0 for every x iff W11 (W⁻¹)11 ≤ 25 (W symmetric positive definite).
  return (Interval(W(0, 0)) * w11_inverse(W)).upper() <= 25.0;
}

std::vector<CaseSpec> certified_cases(const certify::CertifyResult& cr) {
  std::vector<CaseSpec> out;
  for (const auto& c : cr.cases) {
    if (c.verdict != certify::Verdict::kCertified)
      throw std::invalid_argument("appendix suprema need every case certified");
    out.push_back({c.mu, c.eps_sign, c.sign, c.min_abs_lower});
  }
  return out;
}

bool symmetric_quantity(Quantity q) {
  return q == Quantity::kInvHg || q == Quantity::kFg || q == Quantity::kX4 ||
         q == Quantity::kDfDeta;
}

Supremum supremum(Quantity q, const model::Params& prm, const std::vector<CaseSpec>& cases,
                  const SupOptions& o) {
  if (!(o.eta_lo <= o.eta_hi)) throw std::invalid_argument("supremum: empty eta_bar range");
  Supremum s;
  s.upper = -kInf;
  s.attained = -kInf;
  const bool flat = o.eta_lo == o.eta_hi;
  BoxDomain<3> dom;
  dom.axis[0] = Axis{Interval(0.0), interval_two_pi()};
  dom.axis[1] = dom.axis[0];
  dom.axis[2] = Axis{Interval(o.eta_lo), Interval(o.eta_hi)};
  EngineOptions e;
  e.tolerance =
      q == Quantity::kKappa24 || q == Quantity::kKappa22 ? o.kappa_tolerance : o.tolerance;
  e.max_boxes = o.max_boxes;
  e.max_seconds = kInf;  // box budgets only: the result must not depend on timing
  e.init_levels = {3, 3, flat ? 0 : 1};
  Mat3<Interval> W;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) W(i, j) = Interval(o.W_g(i, j));
  const Vec3<Interval> kd(Interval(o.K_diag(0)), Interval(o.K_diag(1)), Interval(o.K_diag(2)));
  const auto& tr = prm.transverse;
  const bool ends = !flat && !o.full_search && eta_end_reducible(q, o.W_g);
  // Symmetries S and M (transverse/symmetry.hpp): both map T² × [−a, a] onto itself and leave
  // the quantity unchanged, so a (μ, −) case with its (μ, +) in the list has its supremum, and
  // for μ = 0 the half α1 ∈ [0, π] attains it.
  const bool sym = o.use_symmetry && !o.keep_leaves && symmetric_quantity(q) &&
                   transverse::eta_range_symmetric(o.eta_lo, o.eta_hi);
  BoxDomain<2> dom2;
  dom2.axis = {dom.axis[0], dom.axis[1]};
  EngineOptions e2 = e;
  e2.init_levels = {3, 3};
  s.case_upper.assign(cases.size(), -kInf);
  s.case_by_symmetry.assign(cases.size(), false);
  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    const CaseSpec& c = cases[ci];
    if (sym && c.eps_sign < 0) {
      const auto plus = std::find_if(cases.begin(), cases.end(), [&](const CaseSpec& d) {
        return d.mu == c.mu && d.eps_sign > 0 && d.sign == c.sign;
      });
      if (plus != cases.end()) {
        s.case_by_symmetry[ci] = true;  // filled after the loop, from (μ, +)
        continue;
      }
    }
    const transverse::FcParams<double> p =
        transverse::Case{c.mu, c.eps_sign}.fc_params(tr.eps1, tr.eps2, tr.eps3, tr.eps4);
    const NegPointwise fn{q,  p,   double(c.sign), c.min_abs_lower, W, w11_inverse(o.W_g),
                          kd, o.k, kDelta};
    BoxDomain<3> cdom = dom;
    BoxDomain<2> cdom2 = dom2;
    if (sym && c.mu == 0) cdom.axis[0].hi = cdom2.axis[0].hi = interval_pi();
    double L = 0;
    std::array<double, 3> best{};
    if (ends) {
      const auto r = minimize<2>(NegPointwiseEnds{fn, o.eta_lo, o.eta_hi}, cdom2, e2);
      L = r.min_lower;
      best = {r.u_point[0], r.u_point[1], o.eta_lo};
      s.boxes += r.boxes;
      s.converged = s.converged && r.stop == bnb::Stop::kConverged;
      if (o.keep_leaves) {
        // −F ≤ −lower on each leaf: an upper bound of the δ-form, hence of the quantity.
        std::vector<SupLeaf> cells;
        cells.reserve(r.leaves.size());
        for (const auto& l : r.leaves)
          cells.push_back(SupLeaf{{l.cell.level[0], l.cell.level[1], 0},
                                  {l.cell.index[0], l.cell.index[1], 0},
                                  -l.lower});
        s.leaves.push_back(std::move(cells));
      }
    } else {
      const auto r = minimize<3>(fn, cdom, e);
      L = r.min_lower;
      best = r.u_point;
      s.boxes += r.boxes;
      s.converged = s.converged && r.stop == bnb::Stop::kConverged;
      if (o.keep_leaves) {
        std::vector<SupLeaf> cells;
        cells.reserve(r.leaves.size());
        for (const auto& l : r.leaves)
          cells.push_back(SupLeaf{l.cell.level, l.cell.index, -l.lower});
        s.leaves.push_back(std::move(cells));
      }
    }
    // The value proven at the best point, of the exact expression (δ = 0): a lower bound
    // (with the end reduction, at the better of the two ends).
    NegPointwise exact = fn;
    exact.delta = 0;
    auto attained_at = [&](const std::array<double, 3>& pt) {
      const auto v =
          exact(std::array<Interval, 3>{Interval(pt[0]), Interval(pt[1]), Interval(pt[2])});
      double best_upper = v[0].upper();
      for (const Interval& b : v) best_upper = std::min(best_upper, b.upper());
      return -best_upper;
    };
    double att = attained_at(best);
    if (ends) {
      const std::array<double, 3> other{best[0], best[1], o.eta_hi};
      const double a2 = attained_at(other);
      if (a2 > att) att = a2, best = other;
    }
    s.case_upper[ci] = -L;
    s.upper = std::max(s.upper, -L);
    if (q == Quantity::kInvHg) att = inv_norm2_lower(p, c, best);
    if (att > s.attained) {
      s.attained = att;
      s.at = best;
      s.mu = c.mu;
      s.eps_sign = c.eps_sign;
    }
  }
  for (std::size_t ci = 0; ci < cases.size(); ++ci)
    if (s.case_by_symmetry[ci])
      for (std::size_t pi = 0; pi < cases.size(); ++pi)
        if (!s.case_by_symmetry[pi] && cases[pi].mu == cases[ci].mu && cases[pi].eps_sign > 0)
          s.case_upper[ci] = s.case_upper[pi];
  return s;
}

namespace {
struct NegX5 {
  Interval A, C;  // |ε5ε6|/4, X|ε6|
  template <typename T>
  T operator()(const std::array<T, 1>& b) const {
    using std::cos;
    using std::sin;
    return -(lit<T>(A) * sin(lit<T>(2) * b[0]) + lit<T>(C) * cos(b[0]));
  }
};
}  // namespace

Supremum x5_limsup(double eps5, double eps6, double X, std::uint64_t max_boxes) {
  // |sin 2β| and |cos β| have period π and are symmetric about π/2, so β ∈ [0, π/2] suffices,
  // where both are ≥ 0.
  BoxDomain<1> dom;
  dom.axis[0] = Axis{Interval(0.0), interval_half_pi()};
  EngineOptions e;
  e.tolerance = 1e-6;
  e.max_boxes = max_boxes;
  e.max_seconds = kInf;
  e.init_level = 4;
  const Interval A = abs(Interval(eps5) * Interval(eps6)) / Interval(4.0);
  const Interval C = Interval(X) * abs(Interval(eps6));
  const auto r = minimize<1>(NegX5{A, C}, dom, e);
  Supremum s;
  s.upper = -r.min_lower;
  s.attained = -r.min_upper;
  s.at = {r.u_point[0], 0, 0};
  s.boxes = r.boxes;
  s.converged = r.stop == bnb::Stop::kConverged;
  return s;
}

Interval eps_h_closed(double eps5, double eps6) {
  // |h|² = ε6² + (ε5² − ε6²) s + c s(1 − s), s = sin²β ∈ [0, 1], c = (ε5ε6)²/4 ≥ 0: concave,
  // maximal at s* = clamp((ε5² − ε6² + c)/(2c), 0, 1) (at s = 1 or 0 when c = 0).
  const Interval e5 = sqr(Interval(eps5)), e6 = sqr(Interval(eps6));
  const Interval c = e5 * e6 / Interval(4.0);
  auto g = [&](const Interval& s) { return e6 + (e5 - e6) * s + c * s * (Interval(1.0) - s); };
  Interval m = max(g(Interval(0.0)), g(Interval(1.0)));
  if (c.lower() > 0) {
    const Interval s = (e5 - e6 + c) / (Interval(2.0) * c);
    const Interval sc(std::clamp(s.lower(), 0.0, 1.0), std::clamp(s.upper(), 0.0, 1.0));
    m = max(m, g(sc));  // g over the enclosure of s* contains g(s*)
  }
  return sqrt(m);
}

}  // namespace skateproof::appendix
