cmake_minimum_required(VERSION 3.25)
project(skateproof VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Verification suite for Morin & Samson, Feedback control of a motorized skateboard (IEEE TAC 2018)")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(SKATEPROOF_BUILD_TESTS "Build the Catch2 tests" ON)
option(SKATEPROOF_BUILD_BENCHMARKS "Build the benchmark programs" ON)
set(SKATEPROOF_SANITIZE "" CACHE STRING "Sanitizers, e.g. address;undefined")

# Soundness: interval code changes the rounding mode at run time, so the optimiser
# must not fold or reorder floating-point operations across it (-frounding-math), and
# must not contract a*b+c into one FMA (-ffp-contract=off). Never -ffast-math/-Ofast.
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -frounding-math -ffp-contract=off)
# Debug information of the default build: line tables only (-g1), enough for stack traces and
# sanitizer reports. Full -g describes every Eigen/interval template instance: one object file
# (appendix/suprema.cpp) was 555 MB instead of 37 MB, and a build 14+ GB, which filled CI's disk.
option(SKATEPROOF_LINE_TABLES_ONLY "RelWithDebInfo: line tables only (-g1) instead of -g" ON)
if(SKATEPROOF_LINE_TABLES_ONLY)
  add_compile_options($<$<CONFIG:RelWithDebInfo>:-g1>)
endif()
if(SKATEPROOF_SANITIZE)
  list(JOIN SKATEPROOF_SANITIZE "," _san)
  # GCC 12 reports false -Wmaybe-uninitialized positives inside libstdc++ (<regex>,
  # std::function) when sanitizers are on; the plain build keeps the warning.
  add_compile_options(-fsanitize=${_san} -fno-omit-frame-pointer -fno-sanitize-recover=all
                      -Wno-maybe-uninitialized)
  add_link_options(-fsanitize=${_san})
endif()

# Fuzzing (tests/fuzz, docs/fuzzing.md): clang only, in its own build directory. Everything is
# instrumented for coverage and built under ASan+UBSan, so a finding anywhere in a reader aborts;
# the fuzz targets themselves link libFuzzer.
option(SKATEPROOF_FUZZ "Build the libFuzzer targets (clang; CC=clang CXX=clang++)" OFF)
if(SKATEPROOF_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SKATEPROOF_FUZZ needs clang (configure with CC=clang CXX=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(PkgConfig REQUIRED)
# Prefixed so that pkg-config's MPFR_*/GMP_* variables do not clash with CGAL's FindMPFR.
pkg_check_modules(SKATEPROOF_MPFR REQUIRED IMPORTED_TARGET GLOBAL mpfr)
pkg_check_modules(SKATEPROOF_GMP REQUIRED IMPORTED_TARGET GLOBAL gmp)
add_library(PkgConfig::MPFR ALIAS PkgConfig::SKATEPROOF_MPFR)
add_library(PkgConfig::GMP ALIAS PkgConfig::SKATEPROOF_GMP)
find_package(tomlplusplus REQUIRED)
find_package(TBB REQUIRED)
find_package(CLI11 QUIET)
find_package(nlohmann_json 3 REQUIRED)
# MPI (docs/mpi.md): montecarlo, table and map across the ranks of mpirun/srun. ON when found;
# the program then links libmpi but initialises MPI only when an MPI launcher started it.
find_package(MPI COMPONENTS C QUIET)
option(SKATEPROOF_MPI "Distribute montecarlo, table and map over MPI ranks (docs/mpi.md)"
       ${MPI_C_FOUND})
if(SKATEPROOF_MPI AND NOT MPI_C_FOUND)
  message(FATAL_ERROR "SKATEPROOF_MPI=ON: MPI not found (Debian: libopenmpi-dev openmpi-bin)")
endif()

# The Python module (docs/python.md), ON when pybind11 and Python's headers are found. The
# interpreter is Debian's /usr/bin/python3 (its numpy, pytest and matplotlib) unless
# -DPython_EXECUTABLE=... names another: a pyenv python3 first on PATH has none of them.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python of the module and its tests")
endif()
find_package(Python 3.9 COMPONENTS Interpreter Development.Module QUIET)
if(Python_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(Python_FOUND AND pybind11_FOUND)
  set(_skateproof_python_found ON)
else()
  set(_skateproof_python_found OFF)
endif()
# Off by default in a sanitizer or fuzz build: an instrumented extension cannot load into an
# uninstrumented interpreter (the ASan runtime must come first), and those builds test the
# library itself.
set(_skateproof_python_default ${_skateproof_python_found})
if(SKATEPROOF_SANITIZE OR SKATEPROOF_FUZZ)
  set(_skateproof_python_default OFF)
endif()
option(SKATEPROOF_PYTHON "Build the Python module skateproof (pybind11, docs/python.md)"
       ${_skateproof_python_default})
if(SKATEPROOF_PYTHON AND NOT _skateproof_python_found)
  message(FATAL_ERROR "SKATEPROOF_PYTHON=ON: pybind11 or Python's headers not found "
                      "(Debian: pybind11-dev python3-dev)")
endif()

include(GNUInstallDirs)
add_subdirectory(src)

if(SKATEPROOF_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 2.13 REQUIRED)
  include(Catch)
  add_subdirectory(tests)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/checks/CMakeLists.txt)
    add_subdirectory(checks)
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/proofs/CMakeLists.txt)
    add_subdirectory(proofs)
  endif()
endif()

# The installed package: find_package(skateproof) or pkg-config (cmake/skateproofPackage.cmake,
# docs/package.md).
include(skateproofPackage)
