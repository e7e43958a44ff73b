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
set -eu
S=${1:?usage: bench_cli.sh SWARMIK BENCH_OUT [ROWS] [HYBRID_ROWS]}
OUT=${2:?usage: bench_cli.sh SWARMIK BENCH_OUT [ROWS] [HYBRID_ROWS]}
ROWS=${3:-100000}
HROWS=${4:-20000}
T=$(mktemp -d "${TMPDIR:-/tmp}/swarmik-benchcli.XXXXXX")
trap 'rm -rf "$T"' EXIT INT TERM

now() { date +%s.%N; }
# median of three wall times of: sh -c "$1"
time3() {
    for k in 1 2 3; do
        t0=$(now); sh -c "$1"; t1=$(now)
        echo "$t0 $t1" | awk '{ printf "%.6f\n", $2 - $1 }'
    done | sort -g | sed -n 2p
}
rate() { awk -v j="$1" -F, '/^== rates/ { on = 1; next } /^== / { on = 0 } on && $1 == j { print $2 }' "$OUT"; }

"$S" sample -n "$ROWS" --seed 11 > "$T/sample.csv"
cut -d, -f5- "$T/sample.csv" > "$T/joints.csv"
head -n $((HROWS + 1)) "$T/sample.csv" | cut -d, -f1-4 > "$T/targets.csv"

echo "job,rows,cli_s,cli_rows_per_s,library_rows_per_s,cli_vs_library"
ts=$(time3 "'$S' sample -n $ROWS --seed 11 > '$T/out.csv'")
echo "$ts" | awk -v n="$ROWS" -v lib="$(rate sample)" \
    '{ printf "sample,%d,%.3f,%.0f,%s,%.3f\n", n, $1, n / $1, lib, (lib > 0 ? n / $1 / lib : 0) }'
tf=$(time3 "'$S' fk '$T/joints.csv' > '$T/out.csv'")
echo "$tf" | awk -v n="$ROWS" -v lib="$(rate fk)" \
    '{ printf "fk,%d,%.3f,%.0f,%s,%.3f\n", n, $1, n / $1, lib, (lib > 0 ? n / $1 / lib : 0) }'
# each run: its wall time and the sum of its rows' compute_time_s (the column before status)
for k in 1 2 3; do
    t0=$(now); "$S" solve --solver hybrid --seed 5 -q "$T/targets.csv" > "$T/hybrid.csv"; t1=$(now)
    awk -F, -v t0="$t0" -v t1="$t1" 'NR > 1 { s += $(NF - 1) } END { printf "%.6f %.6f\n", t1 - t0, s }' \
        "$T/hybrid.csv"
done | sort -g | sed -n 2p | awk -v n="$HROWS" \
    '{ printf "solve_hybrid,%d,%.3f,%.0f,%.0f,%.3f\n", n, $1, n / $1, ($2 > 0 ? n / $2 : 0), $2 / $1 }'
