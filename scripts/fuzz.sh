#!/usr/bin/env bash
# The fuzz step (docs/fuzzing.md): builds the libFuzzer targets of tests/fuzz/ with clang under
# ASan+UBSan in build-fuzz/, replays every file of tests/fuzz/regressions/, then fuzzes each target
# for a bounded time, starting from the committed seed corpora. Any finding fails the step; its
# input is left in build-fuzz/fuzz-artifacts/<target>/.
#
# Environment:
#   SKATEPROOF_FUZZ_SECONDS   seconds per target (default 60)
#   SKATEPROOF_FUZZ_TARGETS   targets to run (default: all, space separated)
#   SKATEPROOF_FUZZ_PARALLEL  targets fuzzed at once (default: the number of cores)
#   SKATEPROOF_FUZZ_BUILD     build directory (default build-fuzz)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${SKATEPROOF_FUZZ_SECONDS:-60}
parallel=${SKATEPROOF_FUZZ_PARALLEL:-$(nproc)}
build=${SKATEPROOF_FUZZ_BUILD:-build-fuzz}
# As in scripts/test.sh: warnings are errors in CI only.
werror=OFF
[ "${CI:-}" = "true" ] && werror=ON
read -r -a targets <<< "${SKATEPROOF_FUZZ_TARGETS:-certificate params grid slice scenario campaign bounds control_state records checker_params}"

CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSKATEPROOF_FUZZ=ON \
  -DSKATEPROOF_BUILD_BENCHMARKS=OFF -DCMAKE_COMPILE_WARNING_AS_ERROR=$werror >/dev/null
cmake --build "$build" -j"$(nproc)" --target "${targets[@]/#/fuzz_}"

# Leaks are findings too; a UBSan report aborts (the build sets -fno-sanitize-recover=all).
export ASAN_OPTIONS=detect_leaks=1
export UBSAN_OPTIONS=print_stacktrace=1
bin=$build/tests/fuzz

for t in "${targets[@]}"; do
  if [ -d "tests/fuzz/regressions/$t" ]; then
    mapfile -t files < <(find "tests/fuzz/regressions/$t" -type f ! -name README.md | sort)
    if ((${#files[@]})); then
      echo "fuzz: replaying ${#files[@]} regression(s) of $t"
      "$bin/fuzz_$t" "${files[@]}" > "$build/fuzz-replay-$t.log" 2>&1 ||
        { cat "$build/fuzz-replay-$t.log"; echo "fuzz: $t: a regression fails" >&2; exit 1; }
    fi
  fi
done

# One target: the committed corpus seeds a scratch corpus (new inputs stay out of the tree).
# -timeout: one input taking longer is a hang; -rss_limit_mb: memory beyond it is a finding.
run_one() {
  local t=$1 work=$build/fuzz-corpus/$1 art=$build/fuzz-artifacts/$1/
  mkdir -p "$work" "$art"
  if "$bin/fuzz_$t" -max_total_time="$seconds" -timeout=30 -rss_limit_mb=2048 -max_len=131072 \
       -print_final_stats=1 -artifact_prefix="$art" "$work" "tests/fuzz/corpus/$t" \
       > "$build/fuzz-$t.log" 2>&1; then
    echo "fuzz: $t: $(grep -E '^#[0-9]+.*(DONE|cov:)' "$build/fuzz-$t.log" | tail -1)"
  else
    tail -60 "$build/fuzz-$t.log"
    echo "fuzz: $t: FINDING, input in $art (log $build/fuzz-$t.log)" >&2
    return 1
  fi
}
export -f run_one
export build bin seconds
printf '%s\n' "${targets[@]}" | xargs -P "$parallel" -I{} bash -c 'run_one {}'
echo "fuzz: no finding in ${#targets[@]} targets x ${seconds} s"
