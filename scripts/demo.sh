#!/bin/sh
# scripts/demo.sh - reproduce Dereli & Koker (2019) with build/swarmik.
#
#   sh scripts/demo.sh            (make demo runs it after building the tool)
#
# Environment (all optional):
#   SWARMIK      the tool                           build/swarmik
#   RESULTS      where CSV, PNG and REPORT.md go    results
#   SEEDS        runs of the single target          10
#   POINT_SEEDS  run seeds of the 100-point study   5
#   JOBS         solves run at once (xargs -P)      2
#   TARGETS      the 100 workspace points           data/targets100.csv
#   RUN_SEED     run seed of the single target      2019
#
# 1. The paper's single target: the FK of the manual pose 45,0,45,0,45,0,0 deg,
#    solved SEEDS times (rows id 1..SEEDS; each row's seed is derived from
#    RUN_SEED and its id) by ABC (NP=100) and PSO (300 particles), 500
#    iterations, no early stop, with a per-iteration trace.
# 2. The 100-point study: TARGETS solved by both solvers at the same settings,
#    once per run seed 1..POINT_SEEDS.
# 4. The path study (scripts/path_study.sh): a 0.1 m circle solved cold and
#    with --follow; Figs. 13-14 and a table in REPORT.md.
# 3. Statistics over the seeds (scripts/groupstats.awk), Fig. 10's arm frames,
#    the summary on stdout and RESULTS/REPORT.md (scripts/report.sh).
# Plots are drawn by scripts/plots.sh (make demo calls it after this).
set -eu

SWARMIK=${SWARMIK:-build/swarmik}
OUT=${RESULTS:-results}
SEEDS=${SEEDS:-10}
POINT_SEEDS=${POINT_SEEDS:-5}
JOBS=${JOBS:-2}
TARGETS=${TARGETS:-data/targets100.csv}
RUN_SEED=${RUN_SEED:-2019}
HERE=$(dirname "$0")
export LC_ALL=C

die() { echo "demo: $*" >&2; exit 1; }
[ -x "$SWARMIK" ] || die "$SWARMIK is missing: run make first"
[ -r "$TARGETS" ] || die "$TARGETS is missing"
mkdir -p "$OUT/tmp"
# Figures of an earlier run would not match this run's numbers.
rm -f "$OUT"/fig*.png
start=$(date +%s)

# The paper's settings: population, 500 iterations, tolerance 0 (never stop early).
ABC_ARGS="--solver abc --pop 100 --iters 500 --tol 0"
PSO_ARGS="--solver pso --pop 300 --iters 500 --tol 0"
# Two variants for Table 3 only: the paper's own onlooker rule (Eq. 10) and the
# classic inertia-weight PSO (w 0.9 -> 0.4, c1 = c2 = 2); the paper does not say
# which PSO it ran.
ABCR_ARGS="$ABC_ARGS --selection roulette"
PSOI_ARGS="$PSO_ARGS --pso-variant inertia"

# --- 1. the single target -----------------------------------------------------
"$SWARMIK" fk 45 0 45 0 45 0 0 > "$OUT/manual.csv"
awk -F, -v n="$SEEDS" 'NR == 1 { print "id,x,y,z" } NR == 2 {
    for (i = 1; i <= n; i++) print i "," $1 "," $2 "," $3 }' "$OUT/manual.csv" > "$OUT/single_targets.csv"

# One job per line: name, solver arguments, run seed, input, trace file or "-".
{
    echo "single_pso|$PSO_ARGS|$RUN_SEED|$OUT/single_targets.csv|$OUT/trace_pso.csv"
    s=1
    while [ "$s" -le "$POINT_SEEDS" ]; do
        echo "points_pso_$s|$PSO_ARGS|$s|$TARGETS|-"
        s=$((s + 1))
    done
    echo "single_psoi|$PSOI_ARGS|$RUN_SEED|$OUT/single_targets.csv|-"
    echo "single_abc|$ABC_ARGS|$RUN_SEED|$OUT/single_targets.csv|$OUT/trace_abc.csv"
    echo "single_abcr|$ABCR_ARGS|$RUN_SEED|$OUT/single_targets.csv|-"
    s=1
    while [ "$s" -le "$POINT_SEEDS" ]; do
        echo "points_abc_$s|$ABC_ARGS|$s|$TARGETS|-"
        s=$((s + 1))
    done
} > "$OUT/tmp/jobs"

# Run the jobs JOBS at a time (the longest, PSO, first); each writes its own files.
tr '\n' '\0' < "$OUT/tmp/jobs" |
    xargs -0 -P "$JOBS" -n 1 sh -c '
        IFS="|"; set -- $1; name=$1; args=$2; seed=$3; in=$4; trace=$5
        IFS=" "; set -f
        if [ "$trace" = "-" ]; then
            "$0" solve $args --seed "$seed" "$in" > "'"$OUT"'/tmp/$name.csv"
        else
            "$0" solve $args --seed "$seed" --trace "$trace" "$in" > "'"$OUT"'/tmp/$name.csv"
        fi || { echo "demo: swarmik solve failed for $name" >&2; exit 255; }
    ' "$SWARMIK" || die "a solve failed"

for f in single_abc single_pso single_abcr single_psoi; do
    mv "$OUT/tmp/$f.csv" "$OUT/$f.csv"
done

# --- 2. the 100-point study: one file per solver, a seed column in front --------
for solver in abc pso; do
    s=1
    while [ "$s" -le "$POINT_SEEDS" ]; do
        awk -v s="$s" 'NR == 1 { if (s == 1) print "seed," $0; next } { print s "," $0 }' \
            "$OUT/tmp/points_${solver}_$s.csv"
        s=$((s + 1))
    done > "$OUT/points_$solver.csv"
done

# --- 3. statistics --------------------------------------------------------------
# col NAME FILE...: print "solver-independent" column numbers by header name.
colnum() { awk -F, -v want="$1" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == want) { print i; exit } exit }' "$2"; }

# Convergence over the seeds: per solver and iteration, the median (min, max)
# best error and the median elapsed time (Figs. 6, 8, 9).
for solver in abc pso; do
    t="$OUT/trace_$solver.csv"
    ci=$(colnum iteration "$t"); ce=$(colnum best_error_m "$t"); cs=$(colnum elapsed_s "$t")
    [ -n "$ci" ] && [ -n "$ce" ] && [ -n "$cs" ] || die "$t lacks iteration, best_error_m or elapsed_s"
    awk -F, -v i="$ci" -v e="$ce" 'NR > 1 { print $i "," $e }' "$t" | sort -t, -k1,1n -k2,2g |
        awk -f "$HERE/groupstats.awk" -v header="iteration" |
        awk -F, -v OFS=, 'NR == 1 { print "iteration,median_m,p90_m,min_m,max_m,n"; next } { print }' > "$OUT/tmp/conv_err"
    awk -F, -v i="$ci" -v e="$cs" 'NR > 1 { print $i "," $e }' "$t" | sort -t, -k1,1n -k2,2g |
        awk -f "$HERE/groupstats.awk" | cut -d, -f2 > "$OUT/tmp/conv_time"
    { echo "elapsed_median_s"; cat "$OUT/tmp/conv_time"; } | paste -d, "$OUT/tmp/conv_err" - > "$OUT/conv_$solver.csv"
done

# Per point over the seeds: median, min and max error and time (Figs. 11, 12).
for solver in abc pso; do
    f="$OUT/points_$solver.csv"
    cid=$(colnum id "$f"); ce=$(colnum error_m "$f"); ct=$(colnum compute_time_s "$f")
    [ -n "$cid" ] && [ -n "$ce" ] && [ -n "$ct" ] || die "$f lacks id, error_m or compute_time_s"
    awk -F, -v a="$cid" -v b="$ce" 'NR > 1 { print $a "," $b }' "$f" | sort -t, -k1,1n -k2,2g |
        awk -f "$HERE/groupstats.awk" | cut -d, -f1,2,4,5 > "$OUT/tmp/pe"
    awk -F, -v a="$cid" -v b="$ct" 'NR > 1 { print $a "," $b }' "$f" | sort -t, -k1,1n -k2,2g |
        awk -f "$HERE/groupstats.awk" | cut -d, -f2,4,5 > "$OUT/tmp/pt"
    { echo "id,err_median_m,err_min_m,err_max_m,time_median_s,time_min_s,time_max_s"
      paste -d, "$OUT/tmp/pe" "$OUT/tmp/pt"; } > "$OUT/points_stats_$solver.csv"
done

# The representative run of each solver on the single target: the one with the
# (lower) median error.  Its trace draws Fig. 7 and its angles Fig. 10.
rep_id() {
    ci=$(colnum id "$1"); ce=$(colnum error_m "$1")
    awk -F, -v a="$ci" -v b="$ce" 'NR > 1 { print $b "," $a }' "$1" | sort -t, -k1,1g -k2,2n |
        awk -F, '{ id[NR] = $2 } END { print id[int((NR + 1) / 2)] }'
}
REP_ABC=$(rep_id "$OUT/single_abc.csv")
REP_PSO=$(rep_id "$OUT/single_pso.csv")
echo "solver,id" > "$OUT/representative.csv"
echo "abc,$REP_ABC" >> "$OUT/representative.csv"
echo "pso,$REP_PSO" >> "$OUT/representative.csv"

# Fig. 10: the arm's joint origins in the manual pose and the two representative solutions.
angles_of() {   # FILE ID -> "q1 ... q7" in degrees
    awk -F, -v want="$2" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
        $c["id"] == want { s = $c["q1"]; for (j = 2; j <= 7; j++) s = s " " $c["q" j]; print s; exit }' "$1"
}
frames() {      # LABEL q1..q7 -> pose,frame,x,y,z rows
    label=$1; shift
    "$SWARMIK" fk --frames -- "$@" | awk -F, -v OFS=, -v p="$label" '
        NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
        { print p, $c["frame"], $c["x"], $c["y"], $c["z"] }'
}
{
    echo "pose,frame,x,y,z"
    frames manual 45 0 45 0 45 0 0
    # shellcheck disable=SC2046
    frames abc $(angles_of "$OUT/single_abc.csv" "$REP_ABC")
    # shellcheck disable=SC2046
    frames pso $(angles_of "$OUT/single_pso.csv" "$REP_PSO")
} > "$OUT/arm.csv"

# --- 4. the path study: a 0.1 m circle, cold and with --follow ------
SWARMIK=$SWARMIK RESULTS=$OUT sh "$HERE/path_study.sh" > /dev/null || die "the path study failed"

rm -rf "$OUT/tmp"
elapsed=$(( $(date +%s) - start ))
RESULTS=$OUT SEEDS=$SEEDS POINT_SEEDS=$POINT_SEEDS RUN_SEED=$RUN_SEED TARGETS=$TARGETS \
    ELAPSED=$elapsed SWARMIK=$SWARMIK sh "$HERE/report.sh"
