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
# Each stage's wall time, on stderr at its end and all together at the end (issue 30: where CI's
# time goes).
stages=()
stage() {
  stages+=("$(printf '%-28s %5d s' "$1" "$((SECONDS - t_stage))")")
  echo "test.sh: ${stages[-1]}" >&2
  t_stage=$SECONDS
}
t_stage=$SECONDS

bash scripts/setup.sh build -DCMAKE_COMPILE_WARNING_AS_ERROR=$werror
stage "set-up and build"
# The code follows .clang-format (whitespace only: include order is left as written).
git ls-files -z '*.cpp' '*.hpp' | xargs -0 clang-format --dry-run --Werror
(cd build && ctest -j"$jobs" --output-on-failure -LE claims)
stage "format and tests"
# The claims ledger (proofs/CLAIMS.md, label claims) after the pass, alone: its rows run
# `ctest --test-dir build -R ...` themselves, which must not share the build's test log with
# a running pass (about 50 s, of which some 30 s rerun the Coq theorems of proofs/theorems/ for
# the Coq-backed rows).
(cd build && ctest --output-on-failure -L claims)
stage "claims ledger"

# Sanitizer pass, in the clang build of the fuzz targets (-ffp-model=strict: the interval code's
# rounding tests run under clang's folding rules too). Skipped: the Coq kernel checks (no C++
# runs there), the re-verification of committed certificates and the mutation campaign (the same
# code as checker_test, 10x slower under ASan), the slow cases, and the tests that drive the
# command line from outside (README, ledger, MPI: the same code as the unit tests).
# Intervals are fine under ASan/UBSan (they keep the rounding mode; valgrind does not).
CC=clang CXX=clang++ bash scripts/setup.sh build-fuzz -DSKATEPROOF_FUZZ=ON \
  -DSKATEPROOF_BUILD_BENCHMARKS=OFF -DCMAKE_COMPILE_WARNING_AS_ERROR=$werror
stage "clang sanitizer build"
(cd build-fuzz && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest -j"$jobs" --output-on-failure -LE "coq|certificate|slow|claims|readme|mpi|package")
stage "sanitizer tests"

# Fuzzing: every target for a bounded time (ten targets, the whole step about 2.5 min on 2 cores).
SKATEPROOF_FUZZ_BUILD=build-fuzz SKATEPROOF_FUZZ_SECONDS=${SKATEPROOF_FUZZ_SECONDS:-30} \
  bash scripts/fuzz.sh
stage "fuzzing"
printf 'test.sh: %s\n' "${stages[@]}" >&2
echo "test.sh: all stages passed in $SECONDS s" >&2
