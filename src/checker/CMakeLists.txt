# The independent certificate checker (issue 4): shares no code with src/certify beyond the
# file format (proofs/FORMAT.md); Arb (not the certifier's interval type) and CGAL.
find_package(CGAL 5.5 REQUIRED)
find_path(ARB_INCLUDE_DIR arb.h REQUIRED)
find_library(ARB_LIBRARY NAMES flint-arb arb REQUIRED)
find_library(FLINT_LIBRARY NAMES flint REQUIRED)

skateproof_layer(checker
  SOURCES reader.cpp coverage.cpp det_hg.cpp verify.cpp
  DEPS CGAL::CGAL ${ARB_LIBRARY} ${FLINT_LIBRARY} PkgConfig::MPFR PkgConfig::GMP TBB::tbb)
target_include_directories(skateproof_checker SYSTEM PRIVATE ${ARB_INCLUDE_DIR})

if(SKATEPROOF_BUILD_BENCHMARKS)
  add_executable(bench_verify bench_verify.cpp)
  target_link_libraries(bench_verify PRIVATE skateproof::checker)
endif()
