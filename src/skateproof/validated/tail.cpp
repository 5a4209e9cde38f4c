#include "skateproof/validated/tail.hpp"

#include <algorithm>
#include <stdexcept>

namespace skateproof::validated {

namespace {

Interval norm3(const Vec3<Interval>& v) { return sqrt(sqr(v(0)) + sqr(v(1)) + sqr(v(2))); }

// e^{−v} for a double v ≥ 0 (the doc of exp_neg).
Interval exp_neg_point(double v) {
  if (v > 1e6) return Interval(0.0, 0x1p-1000);  // e^{−10⁶} < 2^{−10⁶/ln 2}
  int m = 0;
  double y = v;
  while (y > 0.25) y *= 0.5, ++m;  // exact: a power of two, far from underflow
  const Interval Y(y);
  Interval term(1.0), sum(1.0);
  for (int k = 1; k < 12; ++k) {
    term = term * Y / Interval(double(k));  // y^k/k!, positive
    sum = k % 2 ? sum - term : sum + term;
  }
  const double err = (term * Y / Interval(12.0)).upper();  // the first omitted term
  sum += Interval(-err, err);
  for (int i = 0; i < m; ++i) sum = sqr(sum);
  return sum;
}

}  // namespace

LoopQuantities loop_quantities(const sim::Scenario& sc, const sim::Regime& r,
                               const IVec<kLoopDim>& x, const Interval& t) {
  ClState<Interval> s;
  for (int i = 0; i < kLoopDim; ++i) s(i) = x[std::size_t(i)];
  const Vec3<Interval> u_r = sim::u_r_piece_at<Interval>(sc.reference, r.piece, t);
  const Step1Result<Interval> s1 = step1(sc.control, r.mode, s, u_r);
  LoopQuantities out;
  out.q = {abs(s(idx::x4) - s1.tv.x4_star), abs(s(idx::x5) - s1.v_g(0)), norm3(s1.z_g),
           norm3(s1.g_tilde)};
  out.z_xi = norm3(z_xi_of_state(sc.control, r.mode, s, u_r));
  return out;
}

Interval exp_neg(const Interval& x) {
  if (x.upper() < 0) throw std::domain_error("exp_neg: a negative argument");
  const double lo = std::max(0.0, x.lower());
  return Interval(exp_neg_point(x.upper()).lower(), exp_neg_point(lo).upper());
}

}  // namespace skateproof::validated
