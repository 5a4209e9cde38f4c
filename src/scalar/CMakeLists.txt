# Scalars: the rigorous interval type (MPFR for proven endpoint values), Eigen glue.
skateproof_layer(scalar SOURCES interval.cpp
                 DEPS Eigen3::Eigen Boost::boost PkgConfig::MPFR PkgConfig::GMP)

# Benchmark of the interval scalar; lives in checks/ but is added here so that
# checks/CMakeLists.txt stays free for the CI gate.
if(SKATEPROOF_BUILD_BENCHMARKS)
  add_executable(bench_interval ${PROJECT_SOURCE_DIR}/checks/bench_interval.cpp)
  target_link_libraries(bench_interval PRIVATE skateproof::scalar)
endif()
