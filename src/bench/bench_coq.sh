#!/usr/bin/env bash
# CPU time of the Coq re-proof of a committed development (issue 30's row "Coq re-proof of the
# paper set, both readings"): copies proofs/coq/SET to a scratch folder (no .vo lands in the
# tree), then coq_makefile + make -jJOBS, and prints user + system CPU seconds and the wall time.
#   bash src/bench/bench_coq.sh [SET [JOBS]]      (default: paper-section5, 2)
set -euo pipefail
cd "$(dirname "$0")/../.."
set_name=${1:-paper-section5}
jobs=${2:-2}
src=proofs/coq/$set_name
[ -f "$src/_CoqProject" ] || { echo "bench_coq: $src/_CoqProject: no such development" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$src"/*.v "$src"/_CoqProject "$work"/
(cd "$work" && coq_makefile -f _CoqProject -o CoqMakefile >/dev/null)
TIMEFORMAT='%U %S %R'
t=$( { time (cd "$work" && make -f CoqMakefile -j"$jobs" >/dev/null 2>&1); } 2>&1 )
read -r user sys real <<< "$t"
cpu=$(echo "$user + $sys" | bc)
echo "bench_coq $set_name, make -j$jobs: ${cpu} s CPU (${user} s user, ${sys} s system), ${real} s wall"
