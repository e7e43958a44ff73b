#!/bin/sh
# mk/bench_cli.sh SWARMIK BENCH_OUT [ROWS] [HYBRID_ROWS] - rows per second through the CLI.
#
# Times `sample`, `fk` and `solve --solver hybrid` of SWARMIK as whole processes
# (input from a file, output to a file; median of 3 runs) and sets each beside
# the rate of the library alone:
#   sample, fk     the "rates" section of BENCH_OUT (make bench's own output, same run)
#   solve_hybrid   the solver's own time: the sum of the rows' compute_time_s, so
#                  solving_share = that sum / the process's wall time
# Prints CSV: job,rows,cli_s,cli_rows_per_s,library_rows_per_s,cli_vs_library
# (for solve_hybrid the last column is the solving share of the wall time).
#
# What the solving share measures, exactly: compute_time_s is the library's own
# clock (the CLI's CLOCK_MONOTONIC hook), read by swarmik_hybrid_init when it
# starts the solve and after each attempt: the swarm, the LM refinement and the
# preference step of every attempt are inside it.  Outside it, and so counted
# as not solving: process start and exit, reading and parsing the row, building
# the row's problem (swarmik_ik_init) and checking the configuration
# (swarmik_solver_init before the clock starts), the verdict, formatting the
# output row and writing it.  The wall time is of the whole process, fork,
# exec and exit included: WALLTIME (src/tools/walltime.c, which make bench
# builds) reads the clock before it forks and after it waits; without it, two
# date(1) calls around the process, whose figure also holds the second date's
# start-up (tens of ms on a loaded machine).  The run with the median wall time
# of three counts, on a file of HYBRID_ROWS targets from `sample`, output to a
# file.
set -eu
S=${1:?usage: bench_cli.sh SWARMIK BENCH_OUT [ROWS] [HYBRID_ROWS]}
OUT=${2:?usage: bench_cli.sh SWARMIK BENCH_OUT [ROWS] [HYBRID_ROWS]}
ROWS=${3:-100000}
HROWS=${4:-20000}
T=$(mktemp -d "${TMPDIR:-/tmp}/swarmik-benchcli.XXXXXX")
trap 'rm -rf "$T"' EXIT INT TERM

WALLTIME=${WALLTIME:-}
now() { date +%s.%N; }
# wall FILE CMD...: run CMD, its wall time (seconds) into FILE
wall() {
    f=$1
    shift
    if [ -n "$WALLTIME" ] && [ -x "$WALLTIME" ]; then
        "$WALLTIME" "$f" "$@"
    else
        t0=$(now); "$@"; t1=$(now)
        echo "$t0 $t1" | awk '{ printf "%.6f\n", $2 - $1 }' >"$f"
    fi
}
# median of three wall times of CMD... (its output into $T/out.csv)
time3() {
    for k in 1 2 3; do
        wall "$T/wall" "$@" >"$T/out.csv"
        cat "$T/wall"
    done | sort -g | sed -n 2p
}
rate() { awk -v j="$1" -F, '/^== rates/ { on = 1; next } /^== / { on = 0 } on && $1 == j { print $2 }' "$OUT"; }

"$S" sample -n "$ROWS" --seed 11 > "$T/sample.csv"
cut -d, -f5- "$T/sample.csv" > "$T/joints.csv"
head -n $((HROWS + 1)) "$T/sample.csv" | cut -d, -f1-4 > "$T/targets.csv"

echo "job,rows,cli_s,cli_rows_per_s,library_rows_per_s,cli_vs_library"
ts=$(time3 "$S" sample -n "$ROWS" --seed 11)
echo "$ts" | awk -v n="$ROWS" -v lib="$(rate sample)" \
    '{ printf "sample,%d,%.3f,%.0f,%s,%.3f\n", n, $1, n / $1, lib, (lib > 0 ? n / $1 / lib : 0) }'
tf=$(time3 "$S" fk "$T/joints.csv")
echo "$tf" | awk -v n="$ROWS" -v lib="$(rate fk)" \
    '{ printf "fk,%d,%.3f,%.0f,%s,%.3f\n", n, $1, n / $1, lib, (lib > 0 ? n / $1 / lib : 0) }'
# each run: its wall time and the sum of its rows' compute_time_s (the column before status)
for k in 1 2 3; do
    wall "$T/wall" "$S" solve --solver hybrid --seed 5 -q "$T/targets.csv" >"$T/hybrid.csv"
    awk -F, -v w="$(cat "$T/wall")" 'NR > 1 { s += $(NF - 1) } END { printf "%.6f %.6f\n", w, s }' \
        "$T/hybrid.csv"
done | sort -g | sed -n 2p | awk -v n="$HROWS" \
    '{ printf "solve_hybrid,%d,%.3f,%.0f,%.0f,%.3f\n", n, $1, n / $1, ($2 > 0 ? n / $2 : 0), $2 / $1 }'
