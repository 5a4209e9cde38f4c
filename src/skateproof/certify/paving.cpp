#include "skateproof/certify/paving.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "skateproof/bnb/paver.hpp"
#include "skateproof/bnb/search.hpp"
#include "skateproof/certify/region.hpp"
#include "skateproof/scalar/interval.hpp"
#include "skateproof/transverse/case.hpp"
#include "skateproof/transverse/first_subsystem.hpp"

namespace skateproof::certify {
namespace {

// The slice point's ε1..ε4 for any scalar (double, Interval, autodiff): the fixed values, with
// the axes' entries replaced (a ratio axis sets ε_num = x·ε_den, ε_den fixed).
template <typename T>
std::array<T, 4> eps_at(const Slice& s, const T& x, const T& y) {
  std::array<T, 4> e;
  for (int i = 0; i < 4; ++i) e[i] = lit<T>(s.eps[i]);
  auto set = [&](const SliceAxis& a, const T& v) {
    e[a.num - 1] = a.den ? T(v * lit<T>(s.eps[a.den - 1])) : v;
  };
  set(s.x, x);
  set(s.y, y);
  return e;
}

// Numerator N of det H̄_g (first_subsystem.hpp), μ-free, at (α1, α2) and the slice point.
template <typename T>
T numerator(const Slice& s, const T& a1, const T& a2, const T& x, const T& y) {
  const std::array<T, 4> e = eps_at(s, x, y);
  return det_H_g_bar_numerator(transverse::FcParams<T>{e[0], e[1], e[2], e[3], lit<T>(0)}, a1, a2);
}

// sign · N over (α1, α2, x, y): the function the 4-D branch and bound minimises.
struct SignedN {
  const Slice* s;
  double sign;
  template <typename T>
  T operator()(const std::array<T, 4>& v) const {
    return lit<T>(sign) * numerator(*s, v[0], v[1], v[2], v[3]);
  }
};

// Nominal corner of a dyadic cell: lo + (hi − lo)·t, t = i/2^d exact; t = 1 gives hi exactly,
// so the outermost cells end on the slice's bounds and neighbours share their edges.
double corner(const SliceAxis& a, int depth, std::uint64_t i) {
  const double t = std::ldexp(double(i), -depth);
  return t == 1.0 ? a.hi : a.lo + (a.hi - a.lo) * t;
}
// Rigorous enclosure of the same corner.
Interval corner_enclosure(const SliceAxis& a, int depth, std::uint64_t i) {
  const double t = std::ldexp(double(i), -depth);
  if (t == 1.0) return Interval(a.hi);
  return Interval(a.lo) + (Interval(a.hi) - Interval(a.lo)) * Interval(t);
}

constexpr int kAlphaGrid = 32;  // α grid for the witness search (N is a trigonometric
                                // polynomial of degree 2; local refinement follows)

// Searches (in double) witnesses for "not transverse on the whole cell": α⁺ maximising the
// smallest N over the cell's corners and centre, α⁻ minimising the largest (N is affine in ε3
// and in ε4, so for those axes its extremes over the cell are at corners); a grid, then a
// finer grid around each.
void witness_alphas(const Slice& s, const MapCell& c, std::array<double, 2>& amax,
                    std::array<double, 2>& amin) {
  const std::array<std::array<double, 2>, 5> pts{
      {{c.x_lo, c.y_lo},
       {c.x_hi, c.y_lo},
       {c.x_lo, c.y_hi},
       {c.x_hi, c.y_hi},
       {0.5 * (c.x_lo + c.x_hi), 0.5 * (c.y_lo + c.y_hi)}}};
  auto lo_hi = [&](double a1, double a2) {
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& p : pts) {
      const double v = numerator(s, a1, a2, p[0], p[1]);
      lo = std::min(lo, v), hi = std::max(hi, v);
    }
    return std::array<double, 2>{lo, hi};
  };
  const double h = 2 * std::numbers::pi / kAlphaGrid;
  double best_pos = -INFINITY, best_neg = INFINITY;
  for (int i = 0; i < kAlphaGrid; ++i)
    for (int j = 0; j < kAlphaGrid; ++j) {
      const auto v = lo_hi(i * h, j * h);
      if (v[0] > best_pos) best_pos = v[0], amax = {i * h, j * h};
      if (v[1] < best_neg) best_neg = v[1], amin = {i * h, j * h};
    }
  const std::array<double, 2> cmax = amax, cmin = amin;
  constexpr int kFine = 4;  // ±h in steps of h/4
  for (int i = -kFine; i <= kFine; ++i)
    for (int j = -kFine; j <= kFine; ++j) {
      const std::array<double, 2> p{cmax[0] + i * h / kFine, cmax[1] + j * h / kFine};
      const std::array<double, 2> q{cmin[0] + i * h / kFine, cmin[1] + j * h / kFine};
      const double v = lo_hi(p[0], p[1])[0], w = lo_hi(q[0], q[1])[1];
      if (v > best_pos) best_pos = v, amax = p;
      if (w < best_neg) best_neg = w, amin = q;
    }
}

// Proven enclosure of N(α; ε) over the cell X × Y at the point α: the hull of natural
// extensions on a 4 × 4 subdivision (each sub-box an outward enclosure; together they cover
// X × Y), which tames the dependency of the natural extension on one box.
Interval numerator_on_cell(const Slice& s, const std::array<double, 2>& a, const Interval& X,
                           const Interval& Y) {
  constexpr int kSub = 4;
  auto part = [](const Interval& I, int k) {
    const Interval w = Interval(I.upper()) - Interval(I.lower());
    const Interval a0 = Interval(I.lower()) + w * Interval(double(k)) / Interval(double(kSub));
    const Interval a1 = Interval(I.lower()) + w * Interval(double(k + 1)) / Interval(double(kSub));
    return Interval(a0.lower(), a1.upper());
  };
  double lo = INFINITY, hi = -INFINITY;
  for (int i = 0; i < kSub; ++i)
    for (int j = 0; j < kSub; ++j) {
      const Interval v = numerator(s, Interval(a[0]), Interval(a[1]), part(X, i), part(Y, j));
      lo = std::min(lo, v.lower()), hi = std::max(hi, v.upper());
    }
  return Interval(lo, hi);
}

// Proven upper bound of |w|, w = f_c3 + η̄ f_c1 (the w of (36) and of det_H_g_bar_closed),
// over T² × [η_lo, η_hi] × the cell, for one μ and sign of (ε1, ε3): 8 × 8 α boxes.
double w_sup(const std::array<Interval, 4>& e, int mu, int sg, const model::Domain& d) {
  const transverse::FcParams<Interval> p{Interval(double(sg)) * e[0], e[1],
                                         Interval(double(sg)) * e[2], e[3], Interval(double(mu))};
  const Interval eta(d.eta_lo, d.eta_hi);
  const Interval step = interval_two_pi() / Interval(8.0);
  double sup = 0;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) {
      const Interval a1 = Interval(double(i), double(i + 1)) * step;
      const Interval a2 = Interval(double(j), double(j + 1)) * step;
      const Vec4<Interval> fc = f_c(p, a1, a2);
      const Interval w = fc(2) + eta * fc(0);
      sup = std::max({sup, -w.lower(), w.upper()});
    }
  return sup;
}

std::string num(double x, const char* f) {
  char b[64];
  std::snprintf(b, sizeof b, f, x);
  return b;
}

}  // namespace

std::array<double, 4> cell_bounds(const Slice& s, int depth, std::uint32_t ix, std::uint32_t iy) {
  return {corner_enclosure(s.x, depth, ix).lower(), corner_enclosure(s.x, depth, ix + 1ull).upper(),
          corner_enclosure(s.y, depth, iy).lower(),
          corner_enclosure(s.y, depth, iy + 1ull).upper()};
}

std::array<double, 4> slice_eps(const Slice& s, double x, double y) { return eps_at(s, x, y); }

MapCell classify_cell_bnb(const Slice& s, int depth, std::uint32_t ix, std::uint32_t iy) {
  MapCell c;
  c.depth = depth;
  c.ix = ix;
  c.iy = iy;
  c.x_lo = corner(s.x, depth, ix);
  c.x_hi = corner(s.x, depth, ix + 1ull);
  c.y_lo = corner(s.y, depth, iy);
  c.y_hi = corner(s.y, depth, iy + 1ull);
  const auto b = cell_bounds(s, depth, ix, iy);
  const Interval X(b[0], b[1]), Y(b[2], b[3]);

  // Not transverse: α⁺, α⁻ searched in double, then N(α⁺) > 0 > N(α⁻) proven over the whole
  // cell by interval evaluation (α a point).
  std::array<double, 2> amax{}, amin{};
  witness_alphas(s, c, amax, amin);
  const Interval np = numerator_on_cell(s, amax, X, Y);
  const Interval nn = numerator_on_cell(s, amin, X, Y);
  if (np.lower() > 0 && nn.upper() < 0) {
    c.status = CellStatus::kNotTransverse;
    c.alpha_pos = amax;
    c.alpha_neg = amin;
    return c;
  }

  // Transverse: the sign to prove is that of N(0, 0) = ε1ε2ε3ε4/4; if it is not one sign
  // over the cell, N(0, 0) = 0 somewhere in it and the cell cannot be transverse.
  const std::array<Interval, 4> e = eps_at(s, X, Y);
  const Interval p = e[0] * e[1] * e[2] * e[3];
  const double sign = p.lower() > 0 ? 1.0 : p.upper() < 0 ? -1.0 : 0.0;
  if (sign == 0) return c;
  bnb::BoxDomain<4> dom;
  dom.axis[0] = bnb::Axis{Interval(0.0), interval_two_pi()};
  dom.axis[1] = dom.axis[0];
  dom.axis[2] = bnb::Axis{Interval(X.lower()), Interval(X.upper())};
  dom.axis[3] = bnb::Axis{Interval(Y.lower()), Interval(Y.upper())};
  bnb::EngineOptions eo;
  eo.tolerance = 0.5;  // margin within a factor 2 of min |N| on the cell: enough for a map
  eo.max_boxes = s.max_boxes;
  eo.max_seconds = std::numeric_limits<double>::infinity();  // boxes only: reproducible
  eo.init_levels = {2, 2, 0, 0};
  eo.stop_when_negative = true;
  const bnb::EngineResult<4> r = bnb::minimize<4>(SignedN{&s, sign}, dom, eo);
  c.boxes = r.boxes;
  if (r.stop == bnb::Stop::kNegative || !(r.min_lower > 0)) return c;
  c.status = CellStatus::kTransverse;
  c.sign = int(sign);
  c.margin = r.min_lower;
  // |det H̄_g| = |N|/(1 + w²)^{3/2} ≥ margin/(1 + W²)^{3/2}, W ≥ |w| for every μ and sign.
  double W = 0;
  for (const transverse::Case& k : transverse::cases(s.mu, s.sign_switch))
    W = std::max(W, w_sup(e, k.mu, k.eps_sign, s.domain));
  c.det_lower = (Interval(c.margin) / pow_three_halves(Interval(1.0) + sqr(Interval(W)))).lower();
  return c;
}

MapCell classify_cell(const Slice& s, int depth, std::uint32_t ix, std::uint32_t iy) {
  MapCell c = classify_cell_bnb(s, depth, ix, iy);
  c.bnb_decided = c.status != CellStatus::kUndecided;
  const auto b = cell_bounds(s, depth, ix, iy);
  const RegionVerdict v = region_verdict(eps_at(s, Interval(b[0], b[1]), Interval(b[2], b[3])));
  // A cell the branch and bound leaves undecided stays undecided (and is split) even where the
  // theorem decides it, so that every published status carries its margin or witnesses and
  // the shipped maps keep their cells; the theorem then cross-checks every decided cell.
  if (v == RegionVerdict::kUndecided || !c.bnb_decided) return c;
  const CellStatus t =
      v == RegionVerdict::kTransverse ? CellStatus::kTransverse : CellStatus::kNotTransverse;
  // Both routes are proofs about every ε of the cell, so they cannot disagree unless one of
  // them is wrong: never publish such a cell.
  if (c.bnb_decided && c.status != t)
    throw std::logic_error("map: the branch and bound contradicts " + std::string(kRegionTheorem) +
                           " on the cell x [" + num(c.x_lo, "%.17g") + ", " + num(c.x_hi, "%.17g") +
                           "], y [" + num(c.y_lo, "%.17g") + ", " + num(c.y_hi, "%.17g") + "]");
  c.by_theorem = true;
  return c;
}

MapResult build_map(const Slice& s, const ClassifyLevel& classify, const MapHooks& hooks) {
  if (!rounding_self_test())
    throw std::runtime_error(
        "directed rounding does not work on this machine or build: refusing to certify");
  // A cell not classified (cancelled): undecided, which is true of a cell nothing was proven
  // about.
  auto skipped_cell = [&](int depth, const bnb::CellIndex<2>& id) {
    MapCell c;
    c.depth = depth;
    c.ix = id[0];
    c.iy = id[1];
    const auto b = cell_bounds(s, depth, c.ix, c.iy);
    c.x_lo = b[0];
    c.x_hi = b[1];
    c.y_lo = b[2];
    c.y_hi = b[3];
    return c;
  };
  std::atomic<std::uint64_t> skipped{0};
  bnb::PaverRound<2, MapCell> round = classify;
  if (!round)
    round = bnb::parallel_round<2, MapCell>(
        [&](int depth, const bnb::CellIndex<2>& id) {
          return classify_cell(s, depth, id[0], id[1]);
        },
        {hooks.progress, hooks.cancel, skipped_cell, &skipped});
  MapResult m;
  const bnb::Paving<2, MapCell> p = bnb::pave<2, MapCell>(
      {s.initial_depth, s.max_depth},
      [&](int depth, const std::vector<bnb::CellIndex<2>>& cells) {
        std::vector<MapCell> out = round(depth, cells);
        for (const MapCell& c : out) m.boxes += c.boxes;
        return out;
      },
      [](const MapCell& c) {
        return c.status == CellStatus::kUndecided    ? bnb::Decision::kUnknown
               : c.status == CellStatus::kTransverse ? bnb::Decision::kYes
                                                     : bnb::Decision::kNo;
      },
      [&] { return hooks.cancel && hooks.cancel->load(); });
  m.interrupted = p.stopped;
  m.cells_skipped = skipped;
  m.cells_classified = p.cells_tested - m.cells_skipped;
  m.leaves.reserve(p.leaves.size());
  for (const auto& l : p.leaves) m.leaves.push_back(l.value);
  return m;
}

std::vector<std::array<double, 4>> condition_38_boundary(const Slice& s, int n) {
  auto at = [&](double x, double y) {
    const auto e = slice_eps(s, x, y);
    return model::condition_38(e[0], e[1], e[2], e[3]);
  };
  auto px = [&](int i) { return i == n ? s.x.hi : s.x.lo + (s.x.hi - s.x.lo) * i / n; };
  auto py = [&](int j) { return j == n ? s.y.hi : s.y.lo + (s.y.hi - s.y.lo) * j / n; };
  // Where (38) changes along the segment p → q (values differ at the ends): bisection.
  auto cross = [&](double x0, double y0, double x1, double y1) {
    const bool v0 = at(x0, y0);
    for (int k = 0; k < 40; ++k) {
      const double xm = 0.5 * (x0 + x1), ym = 0.5 * (y0 + y1);
      if (at(xm, ym) == v0)
        x0 = xm, y0 = ym;
      else
        x1 = xm, y1 = ym;
    }
    return std::array<double, 2>{0.5 * (x0 + x1), 0.5 * (y0 + y1)};
  };
  std::vector<std::vector<char>> v(n + 1, std::vector<char>(n + 1));
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) v[i][j] = at(px(i), py(j));
  std::vector<std::array<double, 4>> seg;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      // Corners counter-clockwise from (i, j); edge k joins corner k and k + 1.
      const int ci[4] = {i, i + 1, i + 1, i}, cj[4] = {j, j, j + 1, j + 1};
      std::vector<std::array<double, 2>> pts;
      for (int k = 0; k < 4; ++k) {
        const int a = k, b = (k + 1) % 4;
        if (v[ci[a]][cj[a]] != v[ci[b]][cj[b]])
          pts.push_back(cross(px(ci[a]), py(cj[a]), px(ci[b]), py(cj[b])));
      }
      for (std::size_t k = 0; k + 1 < pts.size(); k += 2)
        seg.push_back({pts[k][0], pts[k][1], pts[k + 1][0], pts[k + 1][1]});
    }
  return seg;
}

}  // namespace skateproof::certify
