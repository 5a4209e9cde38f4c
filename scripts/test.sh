#!/usr/bin/env bash
# Set up, build, run every test; then the suite once more in a clang build under AddressSanitizer
# + UBSan, which also holds the libFuzzer targets: their regressions are replayed and each target
# is fuzzed for a bounded time (docs/fuzzing.md).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
# CI builds with warnings as errors; a user's build warns but does not stop.
werror=OFF
[ "${CI:-}" = "true" ] && werror=ON

bash scripts/setup.sh build -DCMAKE_COMPILE_WARNING_AS_ERROR=$werror
# The code follows .clang-format (whitespace only: include order is left as written).
git ls-files -z '*.cpp' '*.hpp' | xargs -0 clang-format --dry-run --Werror
(cd build && ctest -j"$jobs" --output-on-failure -LE claims)
# The claims ledger (proofs/CLAIMS.md, label claims) after the pass, alone: its rows run
# `ctest --test-dir build -R ...` themselves, which must not share the build's test log with
# a running pass (about 50 s, of which some 30 s rerun the Coq theorems of proofs/theorems/ for
# the Coq-backed rows).
(cd build && ctest --output-on-failure -L claims)

# Sanitizer pass, in the clang build of the fuzz targets (-ffp-model=strict: the interval code's
# rounding tests run under clang's folding rules too). Skipped: the Coq kernel checks (no C++
# runs there), the re-verification of committed certificates and the mutation campaign (the same
# code as checker_test, 10x slower under ASan), the slow cases, and the tests that drive the
# command line from outside (README, ledger, MPI: the same code as the unit tests).
# Intervals are fine under ASan/UBSan (they keep the rounding mode; valgrind does not).
CC=clang CXX=clang++ bash scripts/setup.sh build-fuzz -DSKATEPROOF_FUZZ=ON \
  -DSKATEPROOF_BUILD_BENCHMARKS=OFF -DCMAKE_COMPILE_WARNING_AS_ERROR=$werror
(cd build-fuzz && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest -j"$jobs" --output-on-failure -LE "coq|certificate|slow|claims|readme|mpi|package")

# Fuzzing: every target for a bounded time (ten targets, the whole step about 2.5 min on 2 cores).
SKATEPROOF_FUZZ_BUILD=build-fuzz SKATEPROOF_FUZZ_SECONDS=${SKATEPROOF_FUZZ_SECONDS:-30} \
  bash scripts/fuzz.sh
