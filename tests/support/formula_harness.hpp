#pragma once
/// One property harness run over every formula entry point and every scalar (STYLE.md, after
/// Sophus's LieGroupTests<G>). A formula F, with the entry point's other arguments fixed, is a
/// map of kIn doubles to kOut doubles written once for any scalar T:
///
///   struct F {
///     static constexpr int kIn = ..., kOut = ...;
///     template <typename T> std::vector<T> operator()(const std::array<T, kIn>&) const;
///   };
///
/// check_formula(f, x) checks, at the point x, for the scalars of SKATEPROOF_FOR_EACH_SCALAR:
///   Interval  the double value lies in the enclosure of the point and of the boxes x ± r
///             (their corners and seeded samples inside); the width of the enclosure does not
///             grow as r halves, shrinks about as r (first order), and is ~0 at the point;
///   AD<1>, AD<3> over double: the value is the double value (kRelTol); the derivative agrees
///             with central differences (AD<1> along a seeded direction over every input,
///             AD<3> in the first three inputs);
///   AD<3> over Interval: on each box, the value encloses the double values and the derivative
///             encloses AD<3, double>'s at the samples (the mean-value forms of the certifier).
#include <catch2/catch.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "skateproof/scalar/scalars.hpp"
#include "support/tolerances.hpp"

// CHECK(cond) with the message only when cond fails: the harness tests millions of values, and
// Catch's INFO and assertion counting on every one would cost more than the formulas.
#define SKATEPROOF_HARNESS_CHECK(cond, msg) \
  do {                                      \
    if (!(cond)) {                          \
      INFO(msg);                            \
      CHECK((cond));                        \
    }                                       \
  } while (false)

namespace skateproof::test {

template <typename F>
using Inputs = std::array<double, F::kIn>;

/// The formula at x, in the scalar T, every input lifted by `make(i, x_i)`.
/// (kOut values; a std::vector, which -Warray-bounds of GCC 12 does not misread when inlined.)
template <typename T, typename F, typename Make>
std::vector<T> eval_as(const F& f, const Inputs<F>& x, Make make) {
  std::array<T, F::kIn> t;
  for (int i = 0; i < F::kIn; ++i) t[std::size_t(i)] = make(i, x[std::size_t(i)]);
  std::vector<T> out = f(t);
  REQUIRE(out.size() == std::size_t(F::kOut));
  return out;
}

template <typename F>
std::vector<double> eval_double(const F& f, const Inputs<F>& x) {
  return eval_as<double>(f, x, [](int, double v) { return v; });
}

inline bool contains(const Interval& e, double v) { return boost::numeric::in(v, e); }

/// The corners of the box x ± r, then `n` seeded samples inside it.
template <typename F>
std::vector<Inputs<F>> box_samples(const Inputs<F>& x, double r, int n, std::mt19937_64& rng) {
  std::vector<Inputs<F>> v;
  for (unsigned m = 0; m < (1u << F::kIn); ++m) {
    Inputs<F> y = x;
    for (int i = 0; i < F::kIn; ++i) y[std::size_t(i)] += (m >> i & 1u) ? r : -r;
    v.push_back(y);
  }
  std::uniform_real_distribution<double> u(-r, r);
  for (int k = 0; k < n; ++k) {
    Inputs<F> y = x;
    for (auto& yi : y) yi += u(rng);
    v.push_back(y);
  }
  return v;
}

/// Runs every check of the header comment at the point x (`what` names it in failures).
template <typename F>
void check_formula(const F& f, const Inputs<F>& x, const std::string& what, std::mt19937_64& rng) {
  constexpr int kIn = F::kIn, kOut = F::kOut, kDirs = std::min(kIn, 3);
  const auto v = eval_double(f, x);

  // Autodiff over double: value bitwise; derivatives against central differences.
  std::array<double, kIn> dir;
  std::normal_distribution<double> nd;
  for (auto& d : dir) d = nd(rng);
  const auto a1 = eval_as<ADd1>(f, x, [&](int i, double xi) {
    return ADd1(xi, Eigen::Matrix<double, 1, 1>(dir[std::size_t(i)]));
  });
  const auto a3 = eval_as<ADd3>(f, x, [](int i, double xi) {
    return i < 3 ? ad_variable<3, double>(xi, i) : ad_constant<3, double>(xi);
  });
  const auto shifted = [&](int i, double h) {
    Inputs<F> y = x;
    if (i < 0) {
      for (int k = 0; k < kIn; ++k) y[std::size_t(k)] += h * dir[std::size_t(k)];
    } else {
      y[std::size_t(i)] += h;
    }
    return eval_double(f, y);
  };
  for (int j = -1; j < kDirs; ++j) {  // -1: AD<1>'s direction
    const double h = kCentralDiffStep;
    const auto fp = shifted(j, h), fm = shifted(j, -h);
    for (int o = 0; o < kOut; ++o) {
      const std::size_t so = std::size_t(o);
      const double cd = (fp[so] - fm[so]) / (2 * h);
      const double ad = j < 0 ? a1[so].derivatives()(0) : a3[so].derivatives()(j);
      SKATEPROOF_HARNESS_CHECK(close(ad, cd, kCentralDiffRel, kCentralDiffAbs),
                               what << " output " << o << " direction " << j << ": autodiff " << ad
                                    << ", central difference " << cd);
    }
  }
  for (int o = 0; o < kOut; ++o) {
    const std::size_t so = std::size_t(o);
    // Bitwise but for Eigen's matrix products (B_g, q_g, B_ξ), which sum in another order for
    // double (vectorised) than for autodiff: kRelTol.
    SKATEPROOF_HARNESS_CHECK(close(a1[so].value(), v[so]) && close(a3[so].value(), v[so]),
                             what << " output " << o << ": double " << v[so] << ", AD<1> "
                                  << a1[so].value() << ", AD<3> " << a3[so].value());
  }

  // Interval: containment at the point and on shrinking boxes, and first-order convergence.
  const auto point = eval_as<Interval>(f, x, [](int, double xi) { return Interval(xi); });
  std::array<double, kOut> w0{}, prev{};
  for (int o = 0; o < kOut; ++o) {
    const std::size_t so = std::size_t(o);
    w0[so] = boost::numeric::width(point[so]);
    SKATEPROOF_HARNESS_CHECK(
        contains(point[so], v[so]) &&
            w0[so] <= std::max(kPointWidthAbs, kPointWidthRel * std::fabs(v[so])),
        what << " output " << o << ": " << v[so] << " at the point, enclosure " << point[so]);
  }
  double r = kBoxRadius;
  for (int k = 0; k < kHalvings; ++k, r /= 2) {
    const auto box =
        eval_as<Interval>(f, x, [&](int, double xi) { return Interval(xi) + Interval(-r, r); });
    const auto boxd = eval_as<ADi3>(f, x, [&](int i, double xi) {
      const Interval b = Interval(xi) + Interval(-r, r);
      return i < 3 ? ad_variable<3, Interval>(b, i) : ad_constant<3, Interval>(b);
    });
    for (const Inputs<F>& y : box_samples<F>(x, r, kBoxSamples, rng)) {
      const auto vy = eval_double(f, y);
      const auto dy = eval_as<ADd3>(f, y, [](int i, double yi) {
        return i < 3 ? ad_variable<3, double>(yi, i) : ad_constant<3, double>(yi);
      });
      for (int o = 0; o < kOut; ++o) {
        const std::size_t so = std::size_t(o);
        SKATEPROOF_HARNESS_CHECK(contains(box[so], vy[so]) && contains(boxd[so].value(), vy[so]),
                                 what << " output " << o << ", box radius " << r << ": " << vy[so]
                                      << " against " << box[so] << " (Interval), "
                                      << boxd[so].value() << " (AD<3, Interval>)");
        for (int d = 0; d < kDirs; ++d)
          SKATEPROOF_HARNESS_CHECK(contains(boxd[so].derivatives()(d), dy[so].derivatives()(d)),
                                   what << " output " << o << ", box radius " << r
                                        << ", derivative " << d << ": " << dy[so].derivatives()(d)
                                        << " against " << boxd[so].derivatives()(d));
      }
    }
    for (int o = 0; o < kOut; ++o) {
      const std::size_t so = std::size_t(o);
      const double w = boost::numeric::width(box[so]);
      SKATEPROOF_HARNESS_CHECK(
          w >= w0[so] && (k == 0 || (w <= prev[so] && w <= kHalvingRatio * prev[so] + w0[so])),
          what << " output " << o << ", box radius " << r << ": width " << w << ", at radius "
               << 2 * r << ": " << prev[so] << ", at the point: " << w0[so]);
      prev[so] = w;
    }
  }
}

}  // namespace skateproof::test

#undef SKATEPROOF_HARNESS_CHECK
