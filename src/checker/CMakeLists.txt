# The independent certificate checker (issue 4): shares no code with src/certify beyond the
# file format (proofs/FORMAT.md); Arb (not the certifier's interval type) and CGAL.
# The top level's pkg_check_modules(MPFR/GMP) cache MPFR_LIBRARIES = "mpfr;gmp", which CGAL's
# FindMPFR takes for a library path: a fresh configure fails. Hand CGAL the full paths, in
# this directory's scope only.
find_library(SKATEPROOF_MPFR_LIBRARY NAMES mpfr REQUIRED)
find_path(SKATEPROOF_MPFR_INCLUDE_DIR mpfr.h REQUIRED)
find_library(SKATEPROOF_GMP_LIBRARY NAMES gmp REQUIRED)
find_path(SKATEPROOF_GMP_INCLUDE_DIR gmp.h REQUIRED)
set(MPFR_LIBRARIES ${SKATEPROOF_MPFR_LIBRARY})
set(MPFR_INCLUDE_DIR ${SKATEPROOF_MPFR_INCLUDE_DIR})
set(GMP_LIBRARIES ${SKATEPROOF_GMP_LIBRARY})
set(GMP_INCLUDE_DIR ${SKATEPROOF_GMP_INCLUDE_DIR})
find_package(CGAL 5.5 REQUIRED)
find_path(ARB_INCLUDE_DIR arb.h REQUIRED)
find_library(ARB_LIBRARY NAMES flint-arb arb REQUIRED)
find_library(FLINT_LIBRARY NAMES flint REQUIRED)

skateproof_layer(checker
  SOURCES reader.cpp coverage.cpp det_hg.cpp det_closed.cpp verify.cpp
  DEPS CGAL::CGAL ${ARB_LIBRARY} ${FLINT_LIBRARY} PkgConfig::MPFR PkgConfig::GMP TBB::tbb)
target_include_directories(skateproof_checker SYSTEM PRIVATE ${ARB_INCLUDE_DIR})

if(SKATEPROOF_BUILD_BENCHMARKS)
  add_executable(bench_verify bench_verify.cpp)
  target_link_libraries(bench_verify PRIVATE skateproof::checker)
endif()
