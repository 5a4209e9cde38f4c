#include "skateproof/design/search.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include "skateproof/appendix/suprema.hpp"
#include "skateproof/certify/region.hpp"
#include "skateproof/io/decimal.hpp"
#include "skateproof/io/wire.hpp"
#include "skateproof/scalar/interval.hpp"

namespace skateproof::design {
namespace {

namespace bn = boost::numeric;

std::uint32_t lattice_size(const Spec& s) {
  return std::uint32_t(s.search.grid - 1) << s.search.rounds;
}

// The double nearest a decimal that io/decimal.hpp spelled (locale-free).
double read_decimal(const std::string& s) {
  double x = 0;
  std::from_chars(s.data(), s.data() + s.size(), x);
  return x;
}

const char* const kEpsName[6] = {"eps1", "eps2", "eps3", "eps4", "eps5", "eps6"};

certify::CertifyOptions certify_options(const Spec& s) {
  certify::CertifyOptions co;
  co.max_boxes = s.search.certify_max_boxes;
  co.max_seconds = 1e9;  // box budget only: the result is independent of timing
  co.threads = 0;        // nested inside the parallel evaluation
  return co;
}

bounds::Options bounds_options(const Spec& s, bool keep_leaves) {
  bounds::Options bo;
  bo.max_boxes = s.search.max_boxes;
  bo.keep_record_leaves = keep_leaves;
  return bo;
}

model::Params params_of(const Spec& s, const std::array<double, 6>& e) {
  model::Params p = s.base;
  auto& t = p.transverse;
  t.eps1 = e[0];
  t.eps2 = e[1];
  t.eps3 = e[2];
  t.eps4 = e[3];
  t.eps5 = e[4];
  t.eps6 = e[5];
  return p;
}

double margin_of(const certify::CertifyResult& cr) {
  double L = std::numeric_limits<double>::infinity();
  for (const auto& c : cr.cases) L = std::min(L, c.min_abs_lower);
  return L;
}

// |eps5 eps6| / 2, lower end.
double det_hxi_lower(double e5, double e6) {
  return (bn::abs(Interval(e5) * Interval(e6)) / Interval(2.0)).lower();
}

// The smallest eps6 of the range (at or above its lower end) with |eps5 eps6| / 2 >= d proven,
// or NaN when it lies above the range's upper end.
double eps6_for(const Spec& s, double e5) {
  const Range& r6 = s.eps[5];
  const double d = s.constraints.min_det_Hxi;
  double e6 = r6.lo;
  if (r6.searched() && d > 0)
    e6 = std::max(e6, (Interval(2.0 * d) / bn::abs(Interval(e5))).upper());
  e6 = read_decimal(io::upper(e6, 6));  // a short decimal, not below the floor's value
  for (int i = 0; i < 8 && det_hxi_lower(e5, e6) < d; ++i)
    e6 = std::nextafter(e6, std::numeric_limits<double>::infinity());
  if (det_hxi_lower(e5, e6) < d || e6 > r6.hi) return std::numeric_limits<double>::quiet_NaN();
  return e6;
}

// The constraints and box faces at which a feasible point sits (docs/design.md).
std::string binding(const Spec& s, const Point& p, bool rho_caps, double eps5_cap) {
  std::vector<std::string> b;
  const std::uint32_t N = lattice_size(s);
  for (std::size_t i = 0; i < 4; ++i) {
    if (!s.eps[i].searched()) continue;
    if (p.k[i] == 0) b.push_back(std::string(kEpsName[i]) + "=lo");
    if (p.k[i] == N) b.push_back(std::string(kEpsName[i]) + "=hi");
  }
  const Range &r5 = s.eps[4], &r6 = s.eps[5];
  if (rho_caps && p.eps[4] == eps5_cap) b.push_back("rho");
  if (r5.searched() && p.eps[4] == r5.lo) b.push_back("eps5=lo");
  if (r5.searched() && p.eps[4] == r5.hi && !(rho_caps && p.eps[4] == eps5_cap))
    b.push_back("eps5=hi");
  if (s.constraints.min_det_Hxi > 0 && r6.searched() && p.eps[5] > r6.lo) b.push_back("det_Hxi");
  if (r6.searched() && p.eps[5] == r6.lo) b.push_back("eps6=lo");
  if (r6.searched() && p.eps[5] == r6.hi) b.push_back("eps6=hi");
  if (s.constraints.min_margin > 0 && p.margin <= 1.1 * s.constraints.min_margin)
    b.push_back("min_margin");
  if (s.constraints.max_inv_Hg && p.inv_Hg >= 0.9 * *s.constraints.max_inv_Hg)
    b.push_back("max_inv_Hg");
  if (b.empty()) return "none";
  std::string out;
  for (const auto& x : b) out += (out.empty() ? "" : " ") + x;
  return out;
}

// The constraints of the spec that depend on eps1..eps4 only: "" when they hold.
std::string check_first_constraints(const Spec& s, const Point& p) {
  const Constraints& c = s.constraints;
  if (p.margin < c.min_margin)
    return "margin L >= " + io::lower(p.margin) + " is below min_margin " +
           io::shortest(c.min_margin);
  if (c.max_inv_Hg && p.inv_Hg > *c.max_inv_Hg)
    return "sup ||H_g_bar^-1|| <= " + io::upper(p.inv_Hg) + " is above max_inv_Hg " +
           io::shortest(*c.max_inv_Hg);
  return {};
}

// The constraints of (eps5, eps6) on bounds already rebound to them: "" when they hold.
std::string check_eps56(const Spec& s, const bounds::BoundsResult& r, double e5, double e6) {
  if (r.regime != bounds::Regime::kProven) return r.reason;
  if (!(r.kappa_eps5_upper <= s.constraints.rho))
    return "kappa |eps5| <= " + io::upper(r.kappa_eps5_upper) + " is not <= rho " +
           io::shortest(s.constraints.rho);
  if (det_hxi_lower(e5, e6) < s.constraints.min_det_Hxi)
    return "|eps5 eps6|/2 is below min_det_Hxi";
  if (!std::isfinite(r.limsup_g)) return "limsup |g~| not finite";
  return {};
}

void fill_bounds(Point& p, const bounds::BoundsResult& r) {
  p.limsup_g = r.limsup_g;
  p.limsup_z_g = r.limsup_z_g;
  p.kappa = r.kappa_used;
  p.kappa_eps5 = r.kappa_eps5_upper;
  p.inv_Hg = r.inv_Hg.upper;
  p.f_g = r.f_g.upper;
}

}  // namespace

const char* to_string(Status s) {
  switch (s) {
    case Status::kNotTransverse:
      return "not-transverse";
    case Status::kRegionUndecided:
      return "region-undecided";
    case Status::kNotCertified:
      return "not-certified";
    case Status::kInfeasible:
      return "infeasible";
    case Status::kInterrupted:
      return "interrupted";
    default:
      return "feasible";
  }
}

std::array<double, 4> eps_at(const Spec& s, const Lattice& k) {
  const double N = double(lattice_size(s));
  std::array<double, 4> e{};
  for (std::size_t i = 0; i < 4; ++i) {
    const Range& r = s.eps[i];
    // The value is the double of a 12-digit decimal (a short, exact parameter in the files).
    e[i] = !r.searched()       ? r.lo
           : k[i] == 0         ? r.lo
           : double(k[i]) == N ? r.hi
                               : read_decimal(io::nearest(r.lo + (r.hi - r.lo) * (k[i] / N), 12));
  }
  return e;
}

bounds::BoundsResult with_eps56(const bounds::BoundsResult& r, double eps5, double eps6) {
  bounds::BoundsResult b = r;
  b.eps5 = bn::abs(Interval(eps5));
  b.eps6 = bn::abs(Interval(eps6));
  b.eps_h = appendix::eps_h_closed(eps5, eps6);
  b.x5 = appendix::x5_limsup(eps5, eps6, r.x4_star.upper, 20'000);  // as bounds::compute
  b.kappa_eps5_upper = (Interval(b.kappa_used) * b.eps5).upper();
  b.kappa_eps5_attained = (Interval(b.kappa.attained) * b.eps5).lower();
  b.limsup_x4 = b.eps5.upper();
  b.limsup_x5 = b.x5.upper;
  const double inf = std::numeric_limits<double>::infinity();
  b.limsup_z_g = b.limsup_g = inf;
  b.regime = b.kappa_eps5_upper < 1 ? bounds::Regime::kProven : bounds::Regime::kUndecided;
  b.reason = b.regime == bounds::Regime::kProven ? "proven" : "kappa |eps5| not proven < 1";
  if (b.regime == bounds::Regime::kProven) {
    const bounds::Relaxation rl = b.relax(b.limsup_x4, b.limsup_x5);
    b.limsup_z_g = rl.B;
    b.limsup_g = (Interval(rl.B) + Interval(b.f_g.upper)).upper();
    b.relaxation_rate_lower = rl.a;
  }
  return b;
}

Point evaluate(const Spec& s, const Lattice& k) {
  Point pt;
  pt.k = k;
  const auto e = eps_at(s, k);
  pt.eps = {e[0], e[1], e[2], e[3], s.eps[4].lo, s.eps[5].lo};
  switch (certify::region_verdict(e[0], e[1], e[2], e[3])) {
    case certify::RegionVerdict::kNotTransverse:
      pt.status = Status::kNotTransverse;
      pt.reason = std::string("outside the region of ") + certify::kRegionTheorem;
      return pt;
    case certify::RegionVerdict::kUndecided:
      pt.status = Status::kRegionUndecided;
      pt.reason = "the region test is not decisive";
      return pt;
    default:
      break;
  }
  const bounds::CertifiedBounds cb = bounds::certify_then_compute(
      params_of(s, pt.eps), s.bounds, certify_options(s), bounds_options(s, false));
  pt.boxes = cb.certified.boxes;
  if (!cb.bounds) {
    pt.status = Status::kNotCertified;
    pt.reason = std::string("hypothesis 1 ") + certify::to_string(cb.certified.verdict);
    return pt;
  }
  const bounds::BoundsResult& r = *cb.bounds;
  pt.boxes += r.boxes;
  pt.margin = margin_of(cb.certified);
  fill_bounds(pt, r);
  pt.status = Status::kInfeasible;
  pt.reason = check_first_constraints(s, pt);
  if (!pt.reason.empty()) return pt;

  // (eps5, eps6): eps5 scanned over its feasible range, eps6 the smallest the det floor allows
  // (the bound is nondecreasing in |eps6|), then a second scan between the best's neighbours.
  const Range& r5 = s.eps[4];
  double lo5 = r5.lo, hi5 = r5.hi;
  const double cap = (Interval(s.constraints.rho) / Interval(r.kappa_used)).lower();
  bool rho_caps = false;
  if (r5.searched()) {
    if (cap < hi5) hi5 = cap, rho_caps = true;
    if (s.constraints.min_det_Hxi > 0 && s.eps[5].searched())
      lo5 = std::max(lo5,
                     (Interval(2.0 * s.constraints.min_det_Hxi) / Interval(s.eps[5].hi)).upper());
  }
  if (lo5 > hi5) {
    pt.reason = "no eps5 of the range meets both rho and min_det_Hxi";
    return pt;
  }
  double best = std::numeric_limits<double>::infinity();
  std::optional<bounds::BoundsResult> best_b;
  std::string last_why = "no (eps5, eps6) of the ranges meets the constraints";
  auto scan = [&](double a, double b, int n) {
    for (int i = 0; i < n; ++i) {
      // Inner values as 6-digit decimals (short parameters); the ends exactly.
      const double e5 = n == 1   ? a
                        : i == 0 ? a
                        : i == n - 1
                            ? b
                            : read_decimal(io::nearest(a + (b - a) * (double(i) / (n - 1)), 6));
      if (e5 < a || e5 > b) continue;
      const double e6 = eps6_for(s, e5);
      if (std::isnan(e6)) continue;
      bounds::BoundsResult rb = with_eps56(r, e5, e6);
      const std::string why = check_eps56(s, rb, e5, e6);
      if (!why.empty()) {
        last_why = why;
        continue;
      }
      if (rb.limsup_g < best) {
        best = rb.limsup_g;
        best_b = rb;
        pt.eps[4] = e5;
        pt.eps[5] = e6;
      }
    }
  };
  const int n = r5.searched() ? s.search.eps5_steps : 1;
  scan(lo5, hi5, n);
  if (best_b && n > 2) {
    const double h = (hi5 - lo5) / (n - 1);
    scan(std::max(lo5, pt.eps[4] - h), std::min(hi5, pt.eps[4] + h), n);
  }
  if (!best_b) {
    pt.reason = last_why;
    return pt;
  }
  fill_bounds(pt, *best_b);
  pt.det_Hxi = det_hxi_lower(pt.eps[4], pt.eps[5]);
  pt.status = Status::kFeasible;
  pt.reason = binding(s, pt, rho_caps, hi5);
  return pt;
}

Recertified recertify(const Spec& s, const Point& p) {
  Recertified out;
  out.point = p;
  Point& q = out.point;
  out.bounds = bounds::certify_then_compute(params_of(s, p.eps), s.bounds, certify_options(s),
                                            bounds_options(s, true));
  q.status = Status::kInfeasible;
  if (!out.bounds.bounds) {
    q.reason = "re-certification: hypothesis 1 " +
               std::string(certify::to_string(out.bounds.certified.verdict));
    return out;
  }
  const bounds::BoundsResult& r = *out.bounds.bounds;
  q.margin = margin_of(out.bounds.certified);
  q.boxes = out.bounds.certified.boxes + r.boxes;
  fill_bounds(q, r);
  q.det_Hxi = det_hxi_lower(p.eps[4], p.eps[5]);
  std::string why = check_first_constraints(s, q);
  if (why.empty()) why = check_eps56(s, r, p.eps[4], p.eps[5]);
  if (!why.empty()) {
    q.reason = "re-certification: " + why;
    return out;
  }
  q.status = Status::kFeasible;
  return out;
}

std::string to_wire(const Point& p) {
  std::ostringstream os;
  for (auto k : p.k) os << k << ' ';
  for (double e : p.eps) os << io::wire_bits(e) << ' ';
  os << int(p.status);
  for (double x :
       {p.margin, p.limsup_g, p.limsup_z_g, p.kappa, p.kappa_eps5, p.inv_Hg, p.f_g, p.det_Hxi})
    os << ' ' << io::wire_bits(x);
  os << ' ' << p.boxes << '\n' << p.reason;  // the reason, with its spaces, after the line
  return os.str();
}

Point point_from_wire(const std::string& w) {
  const auto nl = w.find('\n');
  if (nl == std::string::npos) throw std::logic_error("distribute: malformed design point");
  io::WireReader r(w.substr(0, nl));
  Point p;
  for (auto& k : p.k) k = std::uint32_t(r.whole());
  for (double& e : p.eps) e = r.real();
  const auto st = r.whole();
  if (st > unsigned(Status::kInterrupted)) throw std::logic_error("distribute: bad design status");
  p.status = Status(st);
  for (double* x : {&p.margin, &p.limsup_g, &p.limsup_z_g, &p.kappa, &p.kappa_eps5, &p.inv_Hg,
                    &p.f_g, &p.det_Hxi})
    *x = r.real();
  p.boxes = r.whole();
  if (!r.done()) throw std::logic_error("distribute: long design point message");
  p.reason = w.substr(nl + 1);
  return p;
}

std::vector<Point> evaluate_parallel(const Spec& s, const std::vector<Lattice>& ks,
                                     const std::atomic<bool>* cancel) {
  std::vector<Point> out(ks.size());
  tbb::parallel_for(std::size_t(0), ks.size(), [&](std::size_t i) {
    if (cancel && cancel->load()) {
      out[i].k = ks[i];
      out[i].status = Status::kInterrupted;
      out[i].reason = "interrupted";
      return;
    }
    out[i] = evaluate(s, ks[i]);
  });
  return out;
}

std::vector<std::size_t> pareto_front(const Spec& s, const std::vector<Point>& pts) {
  const bool use_margin = s.objectives.margin;
  std::vector<std::size_t> front;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Point& a = pts[i];
    if (a.status != Status::kFeasible) continue;
    bool dominated = false;
    for (std::size_t j = 0; j < pts.size() && !dominated; ++j) {
      const Point& b = pts[j];
      if (j == i || b.status != Status::kFeasible) continue;
      const double la = use_margin ? a.margin : 0, lb = use_margin ? b.margin : 0;
      const bool no_worse = b.limsup_g <= a.limsup_g && lb >= la;
      const bool better = b.limsup_g < a.limsup_g || lb > la;
      dominated = no_worse && (better || j < i);
    }
    if (!dominated) front.push_back(i);
  }
  std::sort(front.begin(), front.end(), [&](std::size_t i, std::size_t j) {
    if (pts[i].margin != pts[j].margin) return pts[i].margin > pts[j].margin;
    return pts[i].limsup_g < pts[j].limsup_g;
  });
  return front;
}

SearchResult search(const Spec& s, const BatchEvaluate& eval,
                    const std::function<void(int, std::size_t)>& progress) {
  std::vector<std::size_t> axes;
  for (std::size_t i = 0; i < 4; ++i)
    if (s.eps[i].searched()) axes.push_back(i);
  const std::uint32_t N = lattice_size(s), coarse = std::uint32_t(1) << s.search.rounds;
  std::set<Lattice> seen;
  std::vector<Lattice> batch;
  // Round 0: the grid, in lexicographic order.
  std::vector<std::uint32_t> j(axes.size(), 0);
  for (;;) {
    Lattice k{};
    for (std::size_t a = 0; a < axes.size(); ++a) k[axes[a]] = j[a] * coarse;
    batch.push_back(k);
    std::size_t a = axes.size();
    while (a > 0 && ++j[a - 1] == std::uint32_t(s.search.grid)) j[--a] = 0;
    if (a == 0) break;
  }
  SearchResult res;
  for (int round = 0;; ++round) {
    std::sort(batch.begin(), batch.end());
    for (const auto& k : batch) seen.insert(k);
    std::vector<Point> got = eval(batch);
    for (auto& p : got) {
      res.points.push_back(std::move(p));
      res.round_of.push_back(round);
    }
    res.front = pareto_front(s, res.points);
    if (progress) progress(round, res.points.size());
    if (round == s.search.rounds) break;
    const std::uint32_t step = std::uint32_t(1) << (s.search.rounds - round - 1);
    batch.clear();
    for (std::size_t f : res.front)
      for (std::size_t a : axes)
        for (int sgn : {-1, 1}) {
          Lattice k = res.points[f].k;
          if (sgn < 0 && k[a] < step) continue;
          if (sgn > 0 && k[a] + step > N) continue;
          k[a] = sgn < 0 ? k[a] - step : k[a] + step;
          if (seen.insert(k).second) batch.push_back(k);
        }
  }
  return res;
}

std::string params_text(const Spec& s, const Point& p, const std::string& reference,
                        const std::string& comment) {
  std::ostringstream os;
  std::istringstream c(comment);
  for (std::string line; std::getline(c, line);) os << "# " << line << "\n";
  const auto v = [](double x) { return io::shortest(x); };
  const auto& pl = s.base.plant;
  os << "[plant]\nm = " << v(pl.m) << "\nl = " << v(pl.l) << "\nJ = " << v(pl.J)
     << "\nJb = " << v(pl.Jb) << "\n\n[transverse]\n";
  for (std::size_t i = 0; i < 6; ++i) os << kEpsName[i] << " = " << v(p.eps[i]) << "\n";
  os << "mu = [";
  for (std::size_t i = 0; i < s.base.transverse.mu.size(); ++i)
    os << (i ? ", " : "") << s.base.transverse.mu[i];
  os << "]\nsign_switch = " << (s.base.transverse.sign_switch ? "true" : "false")
     << "\n\n[domain]\neta_bar = [" << v(s.base.domain.eta_lo) << ", " << v(s.base.domain.eta_hi)
     << "]\n\n[gate]\n";
  if (s.constraints.min_margin > 0) os << "min_margin = " << v(s.constraints.min_margin) << "\n";
  os << "appendix = \"proven\"\nreference = \"" << reference << "\"\n";
  return os.str();
}

}  // namespace skateproof::design
