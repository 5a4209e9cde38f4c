#!/usr/bin/env bash
# Usage: mpi_faults.sh CASE SKATEPROOF MPIRUN LIMITED_RUN SOURCE_DIR CAMPAIGN REF_MC WORK
# The faults a cluster brings (docs/mpi.md, "Faults"), one CASE per CTest test:
#   sigint-montecarlo, sigint-table, sigint-map  SIGINT to mpirun (a Ctrl-C at its terminal;
#       mpirun passes it on as SIGTERM 1 s later, so the work must outlast that):
#       the outputs of what was done are written (table and map marked INTERRUPTED, the summary
#       with missing_runs), every finished row, cell or run is the uninterrupted one, and rank 0
#       says it exits 3 (mpirun itself then exits 1: OpenMPI's rule for a signalled mpirun).
#   sigterm-ranks  SIGTERM to every rank (what Slurm sends): the job exits 3 with the summary.
#   disk-one, disk-mpi  runs.rec on a file-size limit (limited_run --fsize, SIGXFSZ ignored: the
#       write fails with EFBIG as a full disk fails with ENOSPC): exit 2 naming runs.rec and the
#       error at once (no summary written); --resume without the limit gives the reference bytes.
#   stall  a worker stops itself (SIGSTOP) after 2 runs: its units go to the other worker after
#       --stall-timeout 4 s (a run takes up to about 2 s on a loaded machine), the outputs are
#       the one-process bytes and the job exits 0 without waiting for the stopped worker.
#   rank0-alone  rank 0 alone reads the inputs and makes the output folder: with the workers in
#       /proc (where no folder can be made, as on a node that cannot reach the output folder)
#       the table is the one-process one; a malformed grid is reported once, not once per rank.
# The signals are sent at a known point: the process that counts the units sends them
# (SKATEPROOF_TEST_SIGINT_AFTER/_PID, cli/progress.hpp), or the script waits for runs.rec to
# hold K records. The references: REF_MC is the one-process output of CAMPAIGN (the fixture of
# checks/mpi_tests.cmake); the table and the map are the committed data/tables and data/maps.
set -uo pipefail
case_=$1 exe=$2 mpirun=$3 limited=$4 src=$5 campaign=$6 ref=$7 work=$8
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() {
  echo "mpi_faults $case_: $*" >&2
  for f in out.txt err.txt; do [ -f "$f" ] && { echo "--- $f"; cat "$f"; } >&2; done
  exit 1
}
mpi=("$mpirun" --oversubscribe)
records() { grep -c '^R .*#[0-9a-f]*$' "$1" 2>/dev/null || echo 0; }

# Every complete R line of a runs.rec is one of the reference's (same run, same bytes); a last
# line without its newline is the torn write that --resume drops.
records_subset() {
  if [ -n "$(tail -c 1 "$1")" ]; then head -n -1 "$1"; else cat "$1"; fi | grep '^R ' | sort >got.rec
  grep '^R ' "$ref/out/runs.rec" | sort >want.rec
  [ -z "$(comm -23 got.rec want.rec)" ] || fail "$1: a record differs from the one-process run"
}

# The same files as the one-process reference, byte for byte (runs.rec: the same lines).
same_as_reference() {
  for f in summary.json runs.csv histograms.dat histograms.gp; do
    cmp -s "$ref/out/$f" "out/$f" || fail "out/$f differs from the one-process output"
  done
  [ "$(sort "$ref/out/runs.rec")" = "$(sort out/runs.rec)" ] || fail "runs.rec lines differ"
}

# Runs "$@" in the background with the SIGINT hook aimed at its own pid (mpirun, once exec'd).
sigint_run() {
  local after=$1
  shift
  (
    export SKATEPROOF_TEST_SIGINT_AFTER=$after SKATEPROOF_TEST_SIGINT_PID=$BASHPID
    exec "${mpi[@]}" -x SKATEPROOF_TEST_SIGINT_AFTER -x SKATEPROOF_TEST_SIGINT_PID "$@"
  ) >out.txt 2>err.txt
}

case $case_ in
sigint-montecarlo)
  sigint_run 4 -np 3 "$exe" montecarlo "$campaign" --out out --threads 1
  rc=$?
  [ "$rc" -ne 0 ] || fail "mpirun exited 0 after SIGINT"
  grep -q 'rank 0 exits 3' err.txt || fail "rank 0 did not exit 3"
  grep -q '"missing_runs"' out/summary.json || fail "the summary has no missing_runs"
  n=$(records out/runs.rec)
  [ "$n" -ge 4 ] && [ "$n" -lt 20 ] || fail "$n runs recorded: expected 4 to 19"
  records_subset out/runs.rec
  "$exe" montecarlo "$campaign" --out out --threads 2 --resume >resume.txt 2>&1
  same_as_reference
  echo "sigint-montecarlo: mpirun $rc, rank 0 exit 3, $n of 20 runs kept; --resume: same bytes"
  ;;
sigint-table)
  # A tolerance of 1e-4 (about 4 s of work on one core) so that the table outlasts mpirun's 1 s
  # before it passes the signal on; the reference is the one-process table at the same settings.
  mkdir -p ref
  "$exe" table "$src/data/grids/paper-neighbourhood.toml" --out ref --max-boxes 200000 \
    --tolerance 1e-4 --threads 2 >/dev/null 2>&1 || fail "the one-process reference table failed"
  sigint_run 5 -np 3 "$exe" table "$src/data/grids/paper-neighbourhood.toml" --out . \
    --max-boxes 200000 --tolerance 1e-4 --threads 1
  rc=$?
  [ "$rc" -ne 0 ] || fail "mpirun exited 0 after SIGINT"
  grep -q 'rank 0 exits 3' err.txt || fail "rank 0 did not exit 3"
  csv=paper-neighbourhood.csv
  [ -f "$csv" ] && [ -f paper-neighbourhood.md ] || fail "no table written"
  grep -q '^# INTERRUPTED: [0-9]* of 162 sets' "$csv" || fail "the CSV is not marked INTERRUPTED"
  skipped=$(grep -c ',interrupted,' "$csv")
  [ "$skipped" -ge 1 ] && [ "$skipped" -le 157 ] || fail "$skipped rows interrupted"
  grep -v '^#' ref/paper-neighbourhood.csv | sort >want
  grep -v '^#' "$csv" | grep -v ',interrupted,' | sort >got
  [ -z "$(comm -23 got want)" ] || fail "finished rows differ from the one-process table"
  echo "sigint-table: mpirun $rc, rank 0 exit 3, $((162 - skipped)) of 162 rows kept as one process"
  ;;
sigint-map)
  # One level deeper than the shipped slice (about 4 s of work on one core), so that the map
  # outlasts mpirun's 1 s before it passes the signal on; the reference is the one-process map.
  sed 's/^max_depth = 8/max_depth = 10/; s/^max_boxes = 20000/max_boxes = 60000/' \
    "$src/data/slices/paper-neighbourhood.toml" >deep.toml
  "$exe" map deep.toml --out ref --threads 2 --no-plots >/dev/null 2>&1 ||
    fail "the one-process reference map failed"
  sigint_run 50 -np 2 "$exe" map deep.toml --out map --threads 1 --no-plots
  rc=$?
  [ "$rc" -ne 0 ] || fail "mpirun exited 0 after SIGINT"
  grep -q 'rank 0 exits 3' err.txt || fail "rank 0 did not exit 3"
  grep -q '^# INTERRUPTED: ' map.csv || fail "the CSV is not marked INTERRUPTED"
  grep -v '^#' ref.csv | sort >want
  grep -v '^#' map.csv | grep -v ',undecided,' | sort >got
  decided=$(($(wc -l <got) - 1))
  [ "$decided" -gt 0 ] || fail "no decided cell kept"
  [ -z "$(comm -23 got want)" ] || fail "decided cells differ from the one-process map"
  echo "sigint-map: mpirun $rc, rank 0 exit 3, $decided decided cells kept as one process"
  ;;
sigterm-ranks)
  "${mpi[@]}" -np 3 "$exe" montecarlo "$campaign" --out out --threads 1 >out.txt 2>err.txt &
  pid=$!
  for _ in $(seq 600); do
    [ "$(records out/runs.rec)" -ge 4 ] && break
    sleep 0.05
  done
  ranks=$(pgrep -P "$pid")
  [ -n "$ranks" ] || fail "no rank found under mpirun"
  kill -TERM $ranks
  wait "$pid"
  rc=$?
  [ "$rc" -eq 3 ] || fail "exit $rc after SIGTERM to every rank, expected 3"
  grep -q '"missing_runs"' out/summary.json || fail "the summary has no missing_runs"
  records_subset out/runs.rec
  echo "sigterm-ranks: exit 3, $(records out/runs.rec) of 20 runs kept"
  ;;
disk-one | disk-mpi)
  # The header and meta line take about 1.4 kB, a record about 0.4 kB: the limit falls in the
  # middle of the 5th record or so, far from the end of the 20.
  limit=3000
  if [ "$case_" = disk-one ]; then
    "$limited" --fsize $limit "$exe" montecarlo "$campaign" --out out --threads 1 >out.txt 2>err.txt
  else  # rank 0 alone is limited (MPMD): the workers write nothing
    "${mpi[@]}" -np 1 "$limited" --fsize $limit "$exe" montecarlo "$campaign" --out out \
      --threads 1 : -np 2 "$exe" montecarlo "$campaign" --out out --threads 1 >out.txt 2>err.txt
  fi
  rc=$?
  [ "$rc" -eq 2 ] || fail "exit $rc on a full runs.rec, expected 2"
  grep -q 'out/runs.rec: (file): cannot append a record (File too large)' err.txt ||
    fail "the message does not name runs.rec and the error"
  [ ! -e out/summary.json ] && [ ! -e out/runs.csv ] || fail "outputs written after the failure"
  size=$(stat -c %s out/runs.rec)
  [ "$size" -le $limit ] || fail "runs.rec is $size bytes, over the limit"
  n=$(records out/runs.rec)
  [ "$n" -ge 1 ] && [ "$n" -lt 20 ] || fail "$n records before the limit"
  records_subset out/runs.rec
  "$exe" montecarlo "$campaign" --out out --threads 2 --resume >resume.txt 2>&1 ||
    fail "--resume failed: $(cat resume.txt)"
  same_as_reference
  echo "$case_: exit 2 at the limit ($size bytes, $n runs); --resume: same bytes"
  ;;
stall)
  SKATEPROOF_TEST_STOP_RANK=1:2 "${mpi[@]}" -x SKATEPROOF_TEST_STOP_RANK -np 3 "$exe" montecarlo \
    "$campaign" --out out --threads 1 --stall-timeout 4 >out.txt 2>err.txt
  rc=$?
  want=$(cat "$ref/exit-code")
  [ "$rc" -eq "$want" ] || fail "exit $rc with a stalled worker, one process $want"
  grep -q 'TEST HOOK: rank 1 stops itself' err.txt || fail "the worker was not stopped"
  grep -q 'rank 1 sent nothing for .* (stall timeout)' err.txt || fail "no stall reported"
  grep -q 'did not answer within the grace period' err.txt || fail "the end waited for rank 1"
  same_as_reference
  echo "stall: exit $rc, rank 1 stopped, its units redone elsewhere; same bytes as one process"
  ;;
rank0-alone)
  grid=$src/data/grids/small.toml
  # Relative --out: the workers, started in /proc, would make /proc/. and /proc/out there.
  "${mpi[@]}" -np 1 "$exe" table "$grid" --out . --threads 2 : -np 2 -wdir /proc "$exe" table \
    "$grid" --out . --threads 2 >out.txt 2>err.txt || fail "a node-local output folder failed"
  for f in small.csv small.md; do
    cmp -s "$ref/../table-one/$f" "$f" || fail "$f differs from the one-process table"
  done
  "${mpi[@]}" -np 3 "$exe" table "$src/checks/bad-grid.toml" --out bad >out.txt 2>err.txt
  rc=$?
  [ "$rc" -eq 2 ] || fail "exit $rc on a malformed grid, expected 2"
  n=$(grep -c '^[^ ]*bad-grid.toml: ' err.txt)
  [ "$n" -eq 1 ] || fail "the input error is printed $n times, expected once"
  echo "rank0-alone: workers in /proc fine, same table; a bad grid reported once, exit 2"
  ;;
*)
  fail "unknown case"
  ;;
esac
