#!/bin/sh
# mk/shard_bench.sh [ROWS] - GNU parallel sharding of a swarmik stream:
# `--pipe -N 25` (one process per 25 rows) against `--pipe --block 1M` (one
# per MiB), on `fk` of ROWS sampled rows (default 100000), where the work per
# row is small and process starts show.  Prints both wall times and their
# ratio (README "The command line" quotes one run).  S=path of the binary.
set -u
S=${S:-build/swarmik}
ROWS=${1:-100000}
command -v parallel >/dev/null 2>&1 || { echo "shard_bench: GNU parallel not installed (sh mk/deps.sh parallel)" >&2; exit 1; }
T=$(mktemp -d "${TMPDIR:-/tmp}/swarmik-shard.XXXXXX")
trap 'rm -rf "$T"' EXIT
"$S" sample -n "$ROWS" >"$T/t.csv" || exit 1
now() { date +%s.%N; }
t0=$(now)
parallel --will-cite --pipe --header : -N 25 -k "$S" fk <"$T/t.csv" | awk 'NR == 1 || !/^id,/' >"$T/n25"
t1=$(now)
parallel --will-cite --pipe --header : --block 1M -k "$S" fk <"$T/t.csv" | awk 'NR == 1 || !/^id,/' >"$T/block"
t2=$(now)
"$S" fk <"$T/t.csv" >"$T/one"
cmp -s "$T/n25" "$T/one" && cmp -s "$T/block" "$T/one" || { echo "shard_bench: sharded output differs" >&2; exit 1; }
awk -v r="$ROWS" -v a="$t0" -v b="$t1" -v c="$t2" 'BEGIN {
    printf "fk, %d rows: parallel --pipe -N 25: %.2f s; --pipe --block 1M: %.2f s (%.1fx faster); same rows as one process\n",
           r, b - a, c - b, (b - a) / (c - b) }'
