#!/bin/sh
# mk/path_bench.sh - warm starts on a smooth path (make bench runs it).
#
#   SWARMIK=build/swarmik sh mk/path_bench.sh [POINTS]
#
# A smooth joint motion of POINTS rows (default 1000; q_j = c_j + 20 sin(2 pi k t + j)
# degrees, inside the paper arm's limits, k = PATH_CYCLES, default 1: steps up to 0.126
# degrees between rows at 1000 points; PATH_CYCLES=5.57 makes them up to 0.7 degrees), its targets by `swarmik fk`, then
# solve --solver hybrid cold, with --follow (default preference: nearest) and
# with --follow --prefer none, each --follow run starting at the motion's
# first joint vector.  Prints per mode: rows ok at 1e-9 m, rows within the
# limits (by the answers' own printed angles against the robot's limits),
# the largest row-to-row joint change against the generating motion's, and
# the median and mean compute_time_s per row (us).  The three modes run
# PATH_REPS times (default 5) in turn, cold, follow, none, cold, ...; the
# answers are the same bits every time, and each time figure is the smallest
# over the repetitions (the run least disturbed by other load on the machine).
set -eu
SWARMIK=${SWARMIK:-build/swarmik}
N=${1:-1000}
REPS=${PATH_REPS:-5}
CYCLES=${PATH_CYCLES:-1}
T=$(mktemp -d "${TMPDIR:-/tmp}/swarmik-pathbench.XXXXXX")
trap 'rm -rf "$T"' EXIT INT TERM
export LC_ALL=C
awk -v n="$N" -v k="$CYCLES" 'BEGIN { pi = atan2(0, -1); split("40 -30 40 20 30 20 30", c, " ")
    printf "id"; for (j = 1; j <= 7; j++) printf ",q%d", j; print ""
    for (i = 0; i < n; i++) { printf "%d", i + 1
        for (j = 1; j <= 7; j++) printf ",%.9f", c[j] + 20 * sin(2 * pi * k * i / n + j); print "" } }' >"$T/q.csv"
"$SWARMIK" fk "$T/q.csv" >"$T/targets.csv"
INIT=$(sed -n 2p "$T/q.csv" | cut -d, -f2-)
GEN=$(awk -F, 'NR > 2 { for (j = 2; j <= 8; j++) { d = $j - p[j]; d = d < 0 ? -d : d; if (d > m) m = d } }
    NR > 1 { for (j = 2; j <= 8; j++) p[j] = $j } END { print m }' "$T/q.csv")
LIMITS=$("$SWARMIK" robot | awk -F, '/^[-0-9.]/ { lo = lo $5 " "; hi = hi $6 " " } END { print lo "|" hi }')
r=0
while [ "$r" -lt "$REPS" ]; do
    "$SWARMIK" solve --solver hybrid --quiet "$T/targets.csv" >"$T/cold.$r.csv"
    "$SWARMIK" solve --solver hybrid --quiet --follow --init "$INIT" "$T/targets.csv" >"$T/follow.$r.csv"
    "$SWARMIK" solve --solver hybrid --quiet --follow --init "$INIT" --prefer none "$T/targets.csv" \
        >"$T/follow_none.$r.csv"
    r=$((r + 1))
done
# every repetition gave the same answers (all but the two time columns)
for m in cold follow follow_none; do
    r=1
    while [ "$r" -lt "$REPS" ]; do
        for k in 0 "$r"; do
            awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i ~ /_time_s$/) t[i] = 1 }
                { s = ""; for (i = 1; i <= NF; i++) if (!(i in t)) s = s $i ","; print s }' "$T/$m.$k.csv" >"$T/$m.cmp$k"
        done
        cmp -s "$T/$m.cmp0" "$T/$m.cmp$r" || { echo "path_bench: $m: repetition $r gave other answers" >&2; exit 1; }
        r=$((r + 1))
    done
    cp "$T/$m.0.csv" "$T/$m.csv"
done
echo "== paths: $N-point smooth joint path, largest generating step $GEN deg; hybrid, 1e-9 m; times: the least of $REPS runs"
echo "mode,points,ok_1e-9,within_limits,max_step_deg,step_vs_motion,median_us,mean_us"
# median and mean compute_time_s (us) of one run
run_times() {
    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
        { n++; t[n] = 1e6 * $(c["compute_time_s"]); sum += t[n] }
        END { for (i = 2; i <= n; i++) { v = t[i]; for (k = i - 1; k >= 1 && t[k] > v; k--) t[k + 1] = t[k]; t[k + 1] = v }
              printf "%.6g %.6g\n", t[int((n + 1) / 2)], sum / n }' "$1"
}
for m in cold follow follow_none; do
    r=0
    while [ "$r" -lt "$REPS" ]; do run_times "$T/$m.$r.csv"; r=$((r + 1)); done |
        sort -g | awk 'NR == 1 { md = $1; mn = $2 } $2 < mn { mn = $2 } END { print md, mn }' >"$T/$m.times"
    awk -F, -v m="$m" -v gen="$GEN" -v lim="$LIMITS" -v tm="$(cat "$T/$m.times")" '
        BEGIN { split(lim, h, "|"); split(h[1], lo, " "); split(h[2], hi, " ") }
        NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
        { n++; ok += ($(c["status"]) == "ok" && $(c["error_m"]) + 0 <= 1e-9); inl = 1
          for (j = 1; j <= 7; j++) { v = $(c["q" j]); if (v < lo[j] - 1e-6 || v > hi[j] + 1e-6) inl = 0
              if (n > 1) { d = v - p[j]; d = d < 0 ? -d : d; if (d > mx) mx = d } p[j] = v }
          within += inl }
        END { split(tm, w, " ")
              printf "%s,%d,%.1f%%,%.1f%%,%.4g,%.2fx,%.3g,%.3g\n", m, n, 100 * ok / n, 100 * within / n, mx,
                  mx / gen, w[1], w[2] }' "$T/$m.csv"
done | tee "$T/summary"
awk -F, '$1 == "cold" { c = $7 } $1 == "follow" { f = $7 } $1 == "follow_none" { g = $7 }
    END { if (f > 0) printf "median time per point: cold / follow %.1fx, cold / follow --prefer none %.1fx\n", c / f, c / g }' "$T/summary"
# The peer (KDL_PATH=build/kdl_path, src/tools/kdl_path.cpp): KDL's LMA from the previous answer.
if [ -n "${KDL_PATH:-}" ] && [ -x "$KDL_PATH" ]; then
    echo "peer,points,ok_1e-9,max_step_deg,median_us,mean_us"
    "$KDL_PATH" "$T/targets.csv" "$INIT" | tee "$T/kdl"
    awk -F, 'FNR == NR { if ($1 == "follow") f = $7; if ($1 == "follow_none") g = $7; next }
        $1 == "kdl_lma_warm" && f > 0 { printf "median time per point: KDL warm-started / follow %.1fx, / follow --prefer none %.1fx\n", $5 / f, $5 / g }' \
        "$T/summary" "$T/kdl"
fi
