// sin_cos (autodiff.hpp): for autodiff over double it forms sin and cos of the value once; its
// results must be bitwise those of Eigen's sin(x) and cos(x), value and every derivative, or
// the simulation (whose rot, H_g and f_c use it) would not reproduce earlier runs.
#include "skateproof/scalar/autodiff.hpp"

#include <bit>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace {

using skateproof::AD;

constexpr std::uint64_t kSeed = 0x5c05ull;

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

template <int N>
bool same_bits(const AD<N, double>& a, const AD<N, double>& b) {
  if (!same_bits(a.value(), b.value())) return false;
  for (int i = 0; i < N; ++i)
    if (!same_bits(a.derivatives()(i), b.derivatives()(i))) return false;
  return true;
}

template <int N>
void check_sin_cos(double v, std::mt19937_64& gen) {
  std::uniform_real_distribution<double> d(-10, 10);
  Eigen::Matrix<double, N, 1> der;
  for (int i = 0; i < N; ++i) der(i) = d(gen);
  const AD<N, double> x(v, der);
  const auto sc = skateproof::sin_cos(x);
  const AD<N, double> s = sin(x), c = cos(x);
  INFO("x = " << v);
  CHECK(same_bits<N>(sc.s, s));
  CHECK(same_bits<N>(sc.c, c));
}

}  // namespace

TEST_CASE("sin_cos of autodiff over double is bitwise Eigen's sin and cos", "[autodiff]") {
  std::mt19937_64 gen(kSeed);
  std::vector<double> xs = {0.0, -0.0, M_PI / 2, -M_PI / 2, M_PI, -M_PI, 1e-300, 3141.59, -1e6};
  std::uniform_real_distribution<double> u(-50, 50);
  for (int k = 0; k < 2000; ++k) xs.push_back(u(gen));
  for (double v : xs) {
    check_sin_cos<1>(v, gen);
    check_sin_cos<3>(v, gen);
  }
}

TEST_CASE("sin_cos of double is sin and cos", "[autodiff]") {
  for (double v : {0.0, 0.5, -2.0, 1e6}) {
    const auto sc = skateproof::sin_cos(v);
    CHECK(same_bits(sc.s, std::sin(v)));
    CHECK(same_bits(sc.c, std::cos(v)));
  }
}
