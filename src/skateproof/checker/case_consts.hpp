#pragma once
/// The constants of (37) and of N(α) (Coq Nc) for one case, as Arb balls, ε1 and ε3 carrying
/// the case's sign (over a constant type C: Ball, or kappa.cpp's Iv): shared by the checker's
/// closed-form transcriptions (det_closed.cpp, kappa.cpp).
#include "skateproof/checker/ball.hpp"
#include "skateproof/checker/det_hg.hpp"

namespace skateproof::checker {

template <class C>
struct CaseConstsT {
  C e1, e2, e3, e4;
  C mu_term;  // (ε1 + ε3) μ: f_c1 = ε1 (s1 + μ) + ε3 (s2 + μ) (37)
  C k3;       // ε1ε2/2: f_c3 = (ε1ε2/4) sin 2α1 − ε4 c2 = (ε1ε2/2) s1 c1 − ε4 c2 (37)
  C n0;       // ε1ε2ε3ε4/4      (Coq Nc)
  C n1;       // ε1²ε2ε4/3       (Coq Nc)
  C n2;       // ε1²ε2²ε3/12     (Coq Nc)
  // f_c4 = (ε1²ε2/6) s1² c1 − (ε3ε4/4) sin 2α2 − ε1ε4 s1 c2, so
  // ∂f_c4/∂α1 = (ε1²ε2/6)(2 s1 c1² − s1³) − ε1ε4 c1 c2, ∂f_c4/∂α2 = −(ε3ε4/2)(c2² − s2²) + ε1ε4 s1
  // s2.
  C p1;  // ε1²ε2/6
  C p2;  // ε3ε4/2
  C p3;  // ε1ε4
};
/// As Arb balls (kappa.cpp converts them outward to its interval type).
using CaseConsts = CaseConstsT<Ball>;

inline CaseConsts case_consts(const CaseParams& p) {
  CaseConsts k;
  const double s = p.eps_sign > 0 ? 1.0 : -1.0;
  const Ball e1(s * p.eps1), e2(p.eps2), e3(s * p.eps3), e4(p.eps4);  // sign flip is exact
  k.e1 = e1;
  k.e2 = e2;
  k.e3 = e3;
  k.e4 = e4;
  k.mu_term = (e1 + e3) * Ball(static_cast<double>(p.mu));
  k.k3 = e1 * e2 / Ball(2.0);
  k.n0 = e1 * e2 * e3 * e4 / Ball(4.0);
  k.n1 = e1 * e1 * e2 * e4 / Ball(3.0);
  k.n2 = e1 * e1 * e2 * e2 * e3 / Ball(12.0);
  k.p1 = e1 * e1 * e2 / Ball(6.0);
  k.p2 = e3 * e4 / Ball(2.0);
  k.p3 = e1 * e4;
  return k;
}

}  // namespace skateproof::checker
