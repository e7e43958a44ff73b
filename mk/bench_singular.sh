#!/bin/sh
# mk/bench_singular.sh SWARMIK [ROWS] - make bench-singular: a smooth 6-D pose path of the
# iiwa 14 near its upright stretched pose (mk/singular_path.sh: the elbow nearly straight,
# the shoulder and the wrist through 0 close by), followed with --follow --init (the motion's
# first row) by the hybrid at 1e-9 m and rad.
#
# Per preference (none; nearest, the default, with --follow's window of 32 rows: --lookahead;
# nearest_alone, the follower without it, --lookahead 0): rows ok, the largest joint step of a row (dq_deg) against the generating
# motion's largest step, rows that move a joint more than 3x it, the first such row, and how
# far the answers drift from the generating motion (the largest joint difference, degrees)
# at the row before the first such jump.  Then, per row of the follower alone where the
# step exceeds 3x: is there an answer within 3x of the previous row's answer?
# (--init there, --max-step 3x the motion's step: the hybrid's retries from the start's neighbourhood; status
# jump says none was found.)  Then two checks of what a follower could change locally: the same
# motion with 10x the rows (smaller steps to track: the largest joint change over each
# original row's span, every 10th answer; the window's 32 rows span 3.2 original rows there),
# and the default started on the motion itself at rows 100 and 200 (no drift before), each
# with its largest step, rows over 3x and the first.
# The docs' copy:
# make bench-singular > build/bench-singular.out && sh mk/readme_singular_block.sh build/bench-singular.out
set -eu
S=${1:?usage: bench_singular.sh SWARMIK [ROWS]}
N=${2:-300}
HERE=$(cd "$(dirname "$0")/.." && pwd)
T=$(mktemp -d "${TMPDIR:-/tmp}/swarmik-bench-singular.XXXXXX")
trap 'rm -rf "$T"' EXIT INT TERM
R="-r $HERE/data/robots/iiwa14.urdf --tip iiwa_link_ee"
sh "$HERE/mk/singular_path.sh" "$N" >"$T/q.csv"
# shellcheck disable=SC2086 # R is a word list on purpose
"$S" fk $R --pose "$T/q.csv" >"$T/p.csv"
GEN=$(awk -F, 'NR > 2 { m = 0; for (j = 2; j <= 8; j++) { d = $j - p[j]; d = d < 0 ? -d : d; if (d > m) m = d } if (m > M) M = m }
    { for (j = 2; j <= 8; j++) p[j] = $j } END { printf "%.4f", M }' "$T/q.csv")
INIT=$(sed -n 2p "$T/q.csv" | cut -d, -f2-)
echo "== singular path: $N rows of a smooth iiwa 14 motion near the upright stretched pose (mk/singular_path.sh), largest generating step $GEN deg; hybrid --follow --init, 1e-9 m and rad"
echo "prefer,rows,ok,max_step_deg,step_vs_motion,rows_over_3x,first_over_3x,drift_before_deg"
for p in none nearest nearest_alone; do
    case $p in nearest_alone) o="--prefer nearest --lookahead 0" ;; *) o="--prefer $p" ;; esac
    # shellcheck disable=SC2086
    "$S" solve --solver hybrid $R --follow --init "$INIT" $o --tol 1e-9 --tol-rot 1e-9 \
        --no-times "$T/p.csv" >"$T/o.$p"
    awk -F, -v p="$p" -v gen="$GEN" '
        NR == FNR { if (FNR > 1) for (j = 1; j <= 7; j++) g[FNR - 1, j] = $(j + 1); next }
        FNR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
        { r = FNR - 1; n++; ok += $(c["status"]) == "ok"; d = $(c["dq_deg"]) + 0
          if (d > M) M = d
          if (d > 3 * gen) { over++; if (!first) { first = r; drift = prev } }
          m = 0; for (j = 1; j <= 7; j++) { x = $(c["q" j]) - g[r, j]; x = x < 0 ? -x : x; if (x > m) m = x }; prev = m }
        END { printf "%s,%d,%d,%.3f,%.1fx,%d,%s,%s\n", p, n, ok, M, M / gen, over, first ? first : "-", first ? sprintf("%.1f", drift) : "-" }' \
        "$T/q.csv" "$T/o.$p"
done
# the follower alone (nearest, no window): is a near answer there at all where it jumped?
awk -F, -v gen="$GEN" 'FNR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    $(c["dq_deg"]) + 0 > 3 * gen { print FNR - 1 }' "$T/o.nearest_alone" >"$T/rows"
near=0 none=0 B=$(awk -v g="$GEN" 'BEGIN { printf "%.4f", 3 * g }')
while read -r r; do
    start=$(sed -n "${r}p" "$T/o.nearest_alone" | cut -d, -f10-16)
    { head -1 "$T/p.csv"; sed -n "$((r + 1))p" "$T/p.csv"; } >"$T/one.csv"
    # shellcheck disable=SC2086
    st=$("$S" solve --solver hybrid $R --init "$start" --max-step "$B" --tol 1e-9 --tol-rot 1e-9 \
        --no-times "$T/one.csv" | awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next } { print $(c["status"]) }')
    if [ "$st" = ok ]; then near=$((near + 1)); else none=$((none + 1)); fi
done <"$T/rows"
echo "rows of the follower alone (nearest_alone: --lookahead 0) over 3x: an answer within 3x the motion's step ($B deg) of the previous row's found on $near, none found on $none"
# smaller steps: the same motion, 10x the rows, its answers every 10th row against the motion's step
F=$((10 * N - 9))
sh "$HERE/mk/singular_path.sh" "$F" >"$T/qf.csv"
# shellcheck disable=SC2086
"$S" fk $R --pose "$T/qf.csv" >"$T/pf.csv"
# shellcheck disable=SC2086
"$S" solve --solver hybrid $R --follow --init "$INIT" --tol 1e-9 --tol-rot 1e-9 --no-times "$T/pf.csv" |
    awk -F, -v gen="$GEN" -v f="$F" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
        (NR - 2) % 10 == 0 { m = 0; for (j = 1; j <= 7; j++) { x = $(c["q" j]) - p[j]; x = x < 0 ? -x : x; if (x > m) m = x; p[j] = $(c["q" j]) }
          if (NR > 2) { if (m > M) M = m; if (m > 3 * gen) { over++; if (!first) first = (NR - 2) / 10 + 1 } } }
        END { printf "the same motion in %d rows (10x finer), every 10th answer: largest step %.3f deg (%.1fx the motion'"'"'s %d-row step), %d rows over 3x, first %s\n", f, M, M / gen, (f + 9) / 10, over, first ? first : "-" }'
# no drift before: the follower started on the motion's own answer at a row
for k in 100 200; do
    { head -1 "$T/p.csv"; tail -n +"$((k + 1))" "$T/p.csv"; } >"$T/pk.csv"
    I=$(sed -n "$((k + 1))p" "$T/q.csv" | cut -d, -f2-)
    # shellcheck disable=SC2086
    "$S" solve --solver hybrid $R --follow --init "$I" --tol 1e-9 --tol-rot 1e-9 --no-times "$T/pk.csv" |
        awk -F, -v gen="$GEN" -v k="$k" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
            { n++; ok += $(c["status"]) == "ok"; d = $(c["dq_deg"]) + 0; r = k + NR - 2
              if (NR > 2 && d > M) M = d
              if (NR > 2 && d > 3 * gen) { over++; if (!first) first = r } }
            END { printf "followed from the motion'"'"'s own answer at row %d (rows %d-%d, %d ok): largest step %.3f deg (%.1fx), %d rows over 3x, first %s\n", k, k, k + n - 1, ok, M, M / gen, over, first ? first : "-" }'
done
