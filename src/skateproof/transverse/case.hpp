#pragma once
/// A case of hypothesis 1 of Prop. 4.1: one μ of (37) and one sign s of (ε1, ε3). Sec. V runs
/// f_c with (s ε1, ε2, s ε3, ε4, μ), s = sgn(u_r1) when the sign switches, so a parameter set is
/// certified case by case. The one place that turns a case into f_c's parameters, for every
/// scalar (certify, appendix, map, Coq export). The independent checker has its own on purpose.
#include <vector>

#include "skateproof/scalar/autodiff.hpp"
#include "skateproof/transverse/transverse.hpp"

namespace skateproof::transverse {

/// FcParams<double> as FcParams<T>: each entry as the literal lit<T> (an Interval point, or
/// autodiff with zero derivatives), so formulas on T take parameters of the same type.
template <typename T>
FcParams<T> fc_params_as(const FcParams<double>& p) {
  return FcParams<T>{lit<T>(p.eps1), lit<T>(p.eps2), lit<T>(p.eps3), lit<T>(p.eps4), lit<T>(p.mu)};
}

struct Case {
  int mu = 0;        // μ ∈ {0, 1} of (37)
  int eps_sign = 1;  // +1: (ε1, ε3) as given; −1: (−ε1, −ε3)
  bool operator==(const Case&) const = default;

  /// (s ε1, ε2, s ε3, ε4, μ) for the set's ε1..ε4, as T. Exact: a sign change rounds nothing.
  template <typename T = double>
  FcParams<T> fc_params(double eps1, double eps2, double eps3, double eps4) const {
    const double s = eps_sign;
    return fc_params_as<T>(FcParams<double>{s * eps1, eps2, s * eps3, eps4, double(mu)});
  }
};

/// The cases of a set, in the order every output lists them: each μ of `mu` in turn, with s = +1
/// and then, when `sign_switch`, s = −1.
inline std::vector<Case> cases(const std::vector<int>& mu, bool sign_switch) {
  std::vector<Case> v;
  for (int m : mu) {
    v.push_back({m, 1});
    if (sign_switch) v.push_back({m, -1});
  }
  return v;
}

}  // namespace skateproof::transverse
