# Scalars: the rigorous interval type (MPFR for proven endpoint values), Eigen glue.
skateproof_layer(scalar SOURCES interval.cpp
                 DEPS Eigen3::Eigen Boost::boost PkgConfig::MPFR PkgConfig::GMP)
# Soundness is a usage requirement: the interval code is header templates compiled in every
# consumer, which changes the rounding mode at run time, so the optimiser must not fold or
# move floating-point operations across it (-frounding-math; clang: -ffp-model=strict) and
# must not contract a*b+c into one FMA (-ffp-contract=off). tests/scalar/interval_fold_test
# shows the unsound fold without them.
target_compile_options(skateproof_scalar PUBLIC
  $<$<CXX_COMPILER_ID:GNU>:-frounding-math>
  $<$<CXX_COMPILER_ID:Clang>:-ffp-model=strict>
  -ffp-contract=off)
