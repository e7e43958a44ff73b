#!/bin/sh
# mk/shard_block.sh [ROWS] [REPEATS] - which GNU parallel block size pays for
# a swarmik solve: one process against `--pipe --block 10k`, `--pipe --block
# 1M` and `--pipepart --block -1` (one block per job slot, read straight from
# the file), on ROWS sampled targets (default 4000), SOLVE_ARGS (default the
# docs' `--no-times`: ABC, 500 cycles).  For each: the least wall time of
# REPEATS runs (default 3) and the CPU seconds (user + system, swarmik and
# parallel together) of that run, and a check that the rows are those of one
# process.  Wall times need an otherwise idle machine; CPU seconds show the
# cost of sharding itself whatever else runs.  S=path of the binary.
set -u
S=${S:-build/swarmik}
ROWS=${1:-4000}
REPEATS=${2:-3}
SOLVE_ARGS=${SOLVE_ARGS:---no-times}
command -v parallel >/dev/null 2>&1 || { echo "shard_block: GNU parallel not installed (sh mk/deps.sh parallel)" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "shard_block: needs /usr/bin/time (package time)" >&2; exit 1; }
T=$(mktemp -d "${TMPDIR:-/tmp}/swarmik-block.XXXXXX")
trap 'rm -rf "$T"' EXIT
"$S" sample -n "$ROWS" >"$T/t.csv" || exit 1
"$S" solve $SOLVE_ARGS <"$T/t.csv" >"$T/one" || exit 1
# measure NAME COMMAND: least wall time of REPEATS runs, with that run's CPU seconds
measure() {
    name=$1 cmd=$2 best=""
    r=0
    while [ $r -lt "$REPEATS" ]; do
        /usr/bin/time -f '%e %U %S' -o "$T/time" sh -c "$cmd" >"$T/out" || exit 1
        cmp -s "$T/out" "$T/one" || { echo "shard_block: $name: rows differ from one process" >&2; exit 1; }
        set -- $(cat "$T/time")
        if [ -z "$best" ] || awk -v a="$1" -v b="$best" 'BEGIN { exit !(a < b) }'; then
            best=$1 cpu=$(awk -v u="$2" -v s="$3" 'BEGIN { printf "%.2f", u + s }')
        fi
        r=$((r + 1))
    done
    printf '%-34s %8.2f %8.2f\n' "$name" "$best" "$cpu"
}
export S SOLVE_ARGS T
printf 'solve %s, %d rows, %s cores; least of %d runs\n' "$SOLVE_ARGS" "$ROWS" "$(getconf _NPROCESSORS_ONLN)" "$REPEATS"
printf '%-34s %8s %8s\n' "sharding" "wall s" "CPU s"
measure "one process" '"$S" solve $SOLVE_ARGS <"$T/t.csv"'
for b in 10k 1M; do
    measure "--pipe --block $b" "parallel --will-cite --pipe --header : --block $b -k \"\$S\" solve \$SOLVE_ARGS <\"\$T/t.csv\" | awk 'NR == 1 || !/^id,/'"
done
measure "--pipepart --block -1" "parallel --will-cite --pipepart -a \"\$T/t.csv\" --header : --block -1 -k \"\$S\" solve \$SOLVE_ARGS | awk 'NR == 1 || !/^id,/'"
