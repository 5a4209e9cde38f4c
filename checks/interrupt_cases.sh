#!/usr/bin/env bash
# Usage: interrupt_cases.sh SKATEPROOF DATA_DIR WORK_DIR
# Ctrl-C keeps what is done (cli/progress.hpp): `table` and `map` receive SIGINT mid-run, the
# signal a terminal's Ctrl-C sends, and must exit 3, mark the output INTERRUPTED, and keep every
# result they reached: each finished table row, and each decided map cell, is exactly the
# committed one (the committed outputs were made by uninterrupted runs of the same commands).
# The process sends the signal to itself at a known point (SKATEPROOF_TEST_SIGINT_AFTER=N: when
# N units are done), so that with one thread the counts are exact, whatever the machine's load.
set -euo pipefail
exe=$1 data=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail() { echo "interrupt_cases: $*" >&2; exit 1; }

# table: SIGINT once 5 of the 162 sets are certified; on one thread the other 157 never start.
set +e
SKATEPROOF_TEST_SIGINT_AFTER=5 "$exe" table "$data/grids/paper-neighbourhood.toml" \
  --out "$work" --max-boxes 20000 --threads 1 >"$work/table.out" 2>"$work/table.err"
rc=$?
set -e
[ "$rc" -eq 3 ] || fail "table: exit $rc after SIGINT, expected 3: $(cat "$work/table.err")"
csv=$work/paper-neighbourhood.csv
[ -f "$csv" ] && [ -f "$work/paper-neighbourhood.md" ] || fail "table: no table written"
grep -q '^# INTERRUPTED: 157 of 162 sets' "$csv" || fail "table: the CSV does not say 157 of 162"
grep -q ', 157 interrupted) in ' "$work/table.out" || fail "table: $(cat "$work/table.out")"
grep -q 'interrupted after 5 of 162 sets' "$work/table.err" || fail "table: $(cat "$work/table.err")"
rows=$(grep -vc '^#' "$csv")
skipped=$(grep -c ',interrupted,' "$csv" || true)
[ "$rows" -eq 163 ] && [ "$skipped" -eq 157 ] || fail "table: $rows lines, $skipped interrupted"
# The interrupted rows have their parameters and condition (38), and no bounds.
grep ',interrupted,' "$csv" | grep -vq ',interrupted,,,,0$' && fail "table: an interrupted row has a bound"
grep -v '^#' "$data/tables/paper-neighbourhood.csv" | sort >"$work/want"
grep -v '^#' "$csv" | grep -v ',interrupted,' | sort >"$work/got"
extra=$(comm -23 "$work/got" "$work/want")
[ -z "$extra" ] || fail "table: finished rows differ from the committed table: $extra"
echo "table: exit 3, 5 of 162 rows finished, all as committed"

# map: SIGINT after 300 cells of the first round that has as many (a deeper one: depth 3 has 64).
set +e
SKATEPROOF_TEST_SIGINT_AFTER=300 "$exe" map "$data/slices/paper-neighbourhood.toml" \
  --out "$work/map" --threads 1 --no-plots >"$work/map.out" 2>"$work/map.err"
rc=$?
set -e
[ "$rc" -eq 3 ] || fail "map: exit $rc after SIGINT, expected 3: $(cat "$work/map.err")"
grep -q '^# INTERRUPTED: ' "$work/map.csv" || fail "map: the CSV does not say it was interrupted"
grep -q 'cells were not classified and are marked undecided' "$work/map.err" ||
  fail "map: $(cat "$work/map.err")"
grep -v '^#' "$data/maps/paper-neighbourhood.csv" | sort >"$work/want"
grep -v '^#' "$work/map.csv" | grep -v ',undecided,' | sort >"$work/got"
decided=$(($(wc -l <"$work/got") - 1))
[ "$decided" -gt 0 ] || fail "map: no decided cell kept"
extra=$(comm -23 "$work/got" "$work/want")
[ -z "$extra" ] || fail "map: decided cells differ from the committed map: $extra"
echo "map: exit 3, $decided decided cells kept, all as committed"
