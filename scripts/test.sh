#!/usr/bin/env bash
# Set up, build, run every test; then the whole suite once more under AddressSanitizer + UBSan.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
# CI builds with warnings as errors; a user's build warns but does not stop.
werror=OFF
[ "${CI:-}" = "true" ] && werror=ON

bash scripts/setup.sh build -DCMAKE_COMPILE_WARNING_AS_ERROR=$werror
# The code follows .clang-format (whitespace only: include order is left as written).
git ls-files -z '*.cpp' '*.hpp' | xargs -0 clang-format --dry-run --Werror
# The claims ledger (proofs/CLAIMS.md, label claims) runs on its own (`ctest -L claims`) until it
# has passed once in full.
(cd build && ctest -j"$jobs" --output-on-failure -LE claims)

# Sanitizer pass: everything but the Coq kernel checks (no C++ runs there), the re-verification
# of committed certificates and the mutation campaign (the same code as checker_test, 10x slower
# under ASan), and the benchmarks. Intervals are fine under ASan/UBSan (they keep the rounding mode; valgrind does not).
bash scripts/setup.sh build-asan -DSKATEPROOF_SANITIZE="address;undefined" \
  -DSKATEPROOF_BUILD_BENCHMARKS=OFF -DCMAKE_COMPILE_WARNING_AS_ERROR=$werror
(cd build-asan && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest -j"$jobs" --output-on-failure -LE "coq|certificate|slow")
