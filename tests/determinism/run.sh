#!/bin/sh
# tests/determinism/run.sh SWARMIK [REAL] - same seed, same input, same bits.
#
# Drives the real binary with --no-times (the only columns that may differ
# between runs are the clock times, and --no-times leaves them out):
#   repeat   two runs of the same command give byte-identical output (solve
#            of every solver, its --trace file, sample, fk);
#   shard    the targets cut into shards, each solved by its own process
#            (three processes at once, and GNU parallel --pipe when it is
#            installed), give the rows of the single run, byte for byte;
#   order    no row depends on the rows before it: the targets reversed,
#            shuffled, thinned to every third row, or behind bad rows give
#            the same row for each id;
#   seed     a different --seed gives different answers (so the checks
#            above can fail).
# REAL is only printed; run it once per precision (make test does).
set -u
S=${1:?usage: run.sh SWARMIK [double|float]}
REAL=${2:-double}
case $S in /*) ;; *) S=$(pwd)/$S ;; esac
. "$(cd "$(dirname "$0")/.." && pwd)/lib.sh"
t_begin "determinism ($REAL)" determinism

# same NAME A B: files A and B are byte-identical and not empty.
same() {
    if [ -s "$2" ] && cmp -s "$2" "$3"; then ok; else
        bad "$1: $2 and $3 differ"; diff "$2" "$3" | head -4 >&2; fi
}
# body FILE: the data rows (no header), sorted by id.
body() { sed 1d "$1" | sort -t, -k1,1n; }

# A few iterations keep this quick; determinism does not depend on the budget.
ITERS="--iters 25"
"$S" sample -n 30 --seed 11 > "$T/targets.csv" || bad "sample failed"
head -1 "$T/targets.csv" > "$T/header"

# Every solver the library offers is checked: one that fails its probe (a
# short solve) fails the suite, it is not left out.
solvers=""
for a in abc pso gabc hybrid; do
    probe="--solver $a -q --no-times"
    [ "$a" = hybrid ] || probe="$probe $ITERS"
    if head -3 "$T/targets.csv" | "$S" solve $probe >/dev/null 2>"$T/err"; then
        solvers="$solvers $a"
    else
        bad "solver $a failed its probe (solve of 2 targets): $(head -1 "$T/err")"
    fi
done

for a in $solvers; do
    opts="--solver $a --seed 7 -q --no-times"
    [ "$a" = hybrid ] || opts="$opts $ITERS"
    # repeat
    "$S" solve $opts "$T/targets.csv" > "$T/$a.1" 2>"$T/err" || bad "$a: solve exit $?"
    "$S" solve $opts < "$T/targets.csv" > "$T/$a.2" || bad "$a: solve from stdin failed"
    same "$a repeat (file, then stdin)" "$T/$a.1" "$T/$a.2"
    rows=$(sed 1d "$T/$a.1" | wc -l | tr -d ' ')
    [ "$rows" -eq 30 ] && ok || bad "$a: $rows rows, expected 30"

    # shard: three processes at once on thirds of the rows, joined in order
    for k in 0 1 2; do
        { cat "$T/header"; sed 1d "$T/targets.csv" | awk -v k=$k 'NR > k * 10 && NR <= (k + 1) * 10'; } \
            > "$T/shard$k.csv"
        "$S" solve $opts "$T/shard$k.csv" > "$T/$a.s$k" &
    done
    wait
    { head -1 "$T/$a.s0"; for k in 0 1 2; do sed 1d "$T/$a.s$k"; done; } > "$T/$a.sharded"
    same "$a sharded in 3 processes" "$T/$a.1" "$T/$a.sharded"
    if command -v parallel >/dev/null 2>&1; then
        parallel --pipe --header 1 -k -N 7 -j 3 "$S" solve $opts < "$T/targets.csv" \
            > "$T/$a.par" 2>/dev/null
        { head -1 "$T/$a.par"; sed 1d "$T/$a.par" | grep -v '^id,'; } > "$T/$a.parjoined"
        same "$a parallel --pipe -N 7" "$T/$a.1" "$T/$a.parjoined"
    elif [ "$a" = abc ]; then
        echo "determinism: GNU parallel --pipe shard checks skipped: parallel is not installed"
    fi

    # order: reversed, shuffled, thinned, behind bad rows: the same row per id
    body "$T/$a.1" > "$T/$a.sorted"
    { cat "$T/header"; sed 1d "$T/targets.csv" | awk '{ l[NR] = $0 } END { for (i = NR; i >= 1; i--) print l[i] }'; } \
        > "$T/reversed.csv"
    "$S" solve $opts "$T/reversed.csv" > "$T/$a.rev"
    body "$T/$a.rev" > "$T/$a.rev.sorted"
    same "$a reversed rows" "$T/$a.sorted" "$T/$a.rev.sorted"
    { cat "$T/header"; sed 1d "$T/targets.csv" | awk 'BEGIN { srand(5) } { print rand() "\t" $0 }' |
        sort -k1,1 | cut -f2-; } > "$T/shuffled.csv"
    "$S" solve $opts "$T/shuffled.csv" > "$T/$a.shuf"
    body "$T/$a.shuf" > "$T/$a.shuf.sorted"
    same "$a shuffled rows" "$T/$a.sorted" "$T/$a.shuf.sorted"
    { cat "$T/header"; sed 1d "$T/targets.csv" | awk 'NR % 3 == 0'; } > "$T/thin.csv"
    "$S" solve $opts "$T/thin.csv" > "$T/$a.thin"
    body "$T/$a.thin" > "$T/$a.thin.sorted"
    awk -F, 'NR == FNR { want[$1] = 1; next } ($1 in want)' "$T/$a.thin.sorted" "$T/$a.sorted" \
        > "$T/$a.thin.want"
    same "$a every third row alone" "$T/$a.thin.want" "$T/$a.thin.sorted"
    { cat "$T/header"; echo "not,a,row"; echo "999,nan,0,0"; sed 1d "$T/targets.csv"; } > "$T/badfirst.csv"
    "$S" solve $opts "$T/badfirst.csv" > "$T/$a.badfirst" 2>/dev/null
    rc=$?
    [ "$rc" -eq 65 ] && ok || bad "$a: bad rows gave exit $rc, expected 65"
    body "$T/$a.badfirst" > "$T/$a.badfirst.sorted"
    same "$a after bad rows" "$T/$a.sorted" "$T/$a.badfirst.sorted"

    # seed: another run seed must change the answers (q columns)
    "$S" solve $(echo "$opts" | sed 's/--seed 7/--seed 8/') "$T/targets.csv" > "$T/$a.seed8"
    if cmp -s "$T/$a.1" "$T/$a.seed8"; then bad "$a: --seed 8 gave the output of --seed 7"; else ok; fi
done

# The per-iteration trace is part of the output: it too must repeat.
"$S" solve --seed 3 -q --no-times $ITERS --trace "$T/trace.1" "$T/shard0.csv" > /dev/null
"$S" solve --seed 3 -q --no-times $ITERS --trace "$T/trace.2" "$T/shard0.csv" > /dev/null
same "trace repeat" "$T/trace.1" "$T/trace.2"

# sample and fk: repeat, and a row does not depend on how many come before or after it.
"$S" sample -n 30 --seed 11 > "$T/targets.2"
same "sample repeat" "$T/targets.csv" "$T/targets.2"
"$S" sample -n 12 --seed 11 > "$T/targets.12"
head -13 "$T/targets.csv" > "$T/targets.head"
same "sample -n 12 is the first 12 rows of -n 30" "$T/targets.head" "$T/targets.12"
cut -d, -f1,5- "$T/targets.csv" > "$T/angles.csv"
"$S" fk "$T/angles.csv" > "$T/fk.1" 2>"$T/err" || bad "fk FILE failed: $(head -1 "$T/err")"
"$S" fk < "$T/angles.csv" > "$T/fk.2" 2>/dev/null
same "fk repeat" "$T/fk.1" "$T/fk.2"

t_end "(solvers:$solvers)"
