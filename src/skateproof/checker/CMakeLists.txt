# The independent certificate checker: shares no code with src/skateproof/certify beyond the
# file format (proofs/FORMAT.md); Arb and CGAL (coverage; Interval_nt for the 3-D norm claims),
# not the certifier's interval type.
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
find_package(Arb REQUIRED)

skateproof_layer(checker
  SOURCES reader.cpp coverage.cpp det_hg.cpp det_closed.cpp kappa.cpp limsups.cpp param_values.cpp
          reference_values.cpp verify.cpp
  DEPS skateproof::io tomlplusplus::tomlplusplus CGAL::CGAL Arb::arb PkgConfig::MPFR PkgConfig::GMP TBB::tbb)
