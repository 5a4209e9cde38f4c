#pragma once
/// The supported scalars, listed once (after Drake's default_scalars.h): double (controller,
/// simulation), autodiff over double (exact derivatives), Interval and autodiff over Interval
/// (certifier, mean-value forms).
#include "skateproof/scalar/autodiff.hpp"
#include "skateproof/scalar/interval.hpp"
#include "skateproof/scalar/interval_eigen.hpp"

namespace skateproof {
using ADd1 = AD<1, double>;
using ADd3 = AD<3, double>;
using ADi3 = AD<3, Interval>;
}  // namespace skateproof

#define SKATEPROOF_FOR_EACH_SCALAR(X) \
  X(double)                           \
  X(::skateproof::ADd1)               \
  X(::skateproof::ADd3)               \
  X(::skateproof::Interval)           \
  X(::skateproof::ADi3)
