#include "skateproof/checker/limsups.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "skateproof/checker/ball.hpp"
#include "skateproof/checker/kappa.hpp"

namespace skateproof::checker {
namespace {

// An upper end as an exact ball.
Ball at(double x) { return Ball(x); }

/// sup over β of |a sin 2β| + |c cos β| (a, c ≥ 0): both terms have period π and are symmetric
/// about π/2, so β ∈ [0, π/2], where g = a sin 2β + c cos β. On 4096 equal pieces, the better of
/// the natural extension and the mean-value form g(m) + |g'(B)| r (g' = 2a cos 2β − c sin β).
double x5_upper(const Ball& a, const Ball& c) {
  constexpr int kPieces = 4096;
  Ball half_pi;
  arb_const_pi(half_pi.get(), kPrec);
  arb_mul_2exp_si(half_pi.get(), half_pi.get(), -1);
  double best = 0;
  for (int i = 0; i < kPieces; ++i) {
    const Ball lo = half_pi * Ball(static_cast<double>(i) / kPieces);
    const Ball hi = half_pi * Ball(static_cast<double>(i + 1) / kPieces);
    Ball b = lo;
    arb_union(b.get(), lo.get(), hi.get(), kPrec);
    auto g = [&](const Ball& x, Ball* deriv) {
      Ball s2, c2, s1, c1;
      arb_sin_cos(s2.get(), c2.get(), (Ball(2.0) * x).get(), kPrec);
      arb_sin_cos(s1.get(), c1.get(), x.get(), kPrec);
      if (deriv) *deriv = Ball(2.0) * a * c2 - c * s1;
      return a * s2 + c * c1;
    };
    Ball dg;
    const double natural = upper_of(g(b, &dg), 1);
    const Ball m = (lo + hi) / Ball(2.0);
    const Ball r = (hi - lo) / Ball(2.0);
    const double mv = upper_of(g(m, nullptr) + abs_upper(dg) * abs_upper(r), 1);
    best = std::max(best, std::min(natural, mv));
  }
  return best;
}

}  // namespace

Limsups appendix_limsups(int step1, const SupremaUpper& s, double eps5, double eps6, double eps_g,
                         const std::array<double, 9>& K_g) {
  Limsups out;
  const Ball one(1.0), two(2.0), four(4.0);
  const Ball e5 = abs_upper(Ball(eps5)), e6 = abs_upper(Ball(eps6));  // exact: |ε| of a double
  const Ball kappa = at(s.kappa);
  const Ball kx = kappa * e5;
  out.kappa_eps5_upper = upper_of(kx, 1);
  out.eps5_bar_lower = s.kappa > 0 ? lower_of(one / kappa, 1) : 0;
  out.proven = out.kappa_eps5_upper < 1;
  out.lambda_lower = lambda_min_lower(K_g);
  out.x5_sup = x5_upper(e5 * e6 / four, at(s.x4_star) * e6);
  out.x4 = upper_of(e5, 1);
  out.x5 = out.x5_sup;
  const double inf = std::numeric_limits<double>::infinity();
  out.z_g = out.g = inf;
  if (!out.proven || !(out.lambda_lower > 0)) return out;  // no |z_g|, |g̃| bound
  const Ball a = Ball(out.lambda_lower) * (one - kx);
  const Ball x5 = at(out.x5_sup);
  const Ball sigma3 = sqrt(one + at(s.f12) * at(s.f12));
  Ball b1 = x5 * (at(s.sigma1) + e5 * sigma3), b0;
  if (step1 == 24) {
    const Ball half_root_eps_g = sqrt(Ball(eps_g)) / two;
    b1 = b1 + e5 * (kappa * at(s.q0) + half_root_eps_g * at(s.beta1));
    b0 = e5 * half_root_eps_g * at(s.beta0);
  } else {
    b1 = b1 + e5 * at(s.rho22);
  }
  // B falls with a and rises with b1, b0: evaluated at a's lower and the b's upper ends.
  const Ball al(lower_of(a, 1)), b1u(upper_of(b1, 1)), b0u(std::max(0.0, upper_of(b0, 1)));
  const Ball B = (b1u + sqrt(b1u * b1u + four * al * b0u)) / (two * al);
  out.a = lower_of(al, 1);
  out.b1 = upper_of(b1u, 1);
  out.b0 = upper_of(b0u, 1);
  out.z_g = upper_of(B, 1);
  out.g = upper_of(Ball(out.z_g) + at(s.f_g), 1);
  return out;
}

}  // namespace skateproof::checker
