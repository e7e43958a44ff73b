#!/bin/sh
# scripts/path_study.sh - the demo's path study: the tool traces a
# closed curve, solved cold and with --follow.
#
#   SWARMIK=build/swarmik RESULTS=results sh scripts/path_study.sh
#
# The curve: a circle of radius PATH_RADIUS m (default 0.1) in the x-z plane
# around the FK of the paper's manual pose 45,0,45,0,45,0,0, PATH_POINTS
# points (default 200), closed (the last point is next to the first).  Both
# runs use the hybrid solver (1e-9 m); --follow starts at the manual pose.
# Writes RESULTS/path_targets.csv, path_cold.csv, path_follow.csv (solve's
# rows plus step_deg: the largest joint change from the row before) and
# path_summary.csv (one row per mode), which scripts/report.sh and the
# figures 13 and 14 read.
set -eu
SWARMIK=${SWARMIK:-build/swarmik}
OUT=${RESULTS:-results}
N=${PATH_POINTS:-200}
R=${PATH_RADIUS:-0.1}
export LC_ALL=C
"$SWARMIK" fk 45 0 45 0 45 0 0 | awk -F, -v n="$N" -v r="$R" 'NR == 2 {
    pi = atan2(0, -1); print "id,x,y,z"
    for (i = 0; i < n; i++)
        printf "%d,%.17g,%.17g,%.17g\n", i + 1, $1 + r * cos(2 * pi * i / n), $2, $3 + r * sin(2 * pi * i / n) }' \
    > "$OUT/path_targets.csv"
# with_steps: solve's rows plus step_deg (the largest joint change from the row before; 0 first)
with_steps() {
    awk -F, -v OFS=, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; print $0, "step_deg"; next }
        { m = 0; for (j = 1; j <= 7; j++) { v = $(c["q" j]); if (NR > 2) { d = v - p[j]; d = d < 0 ? -d : d
              if (d > m) m = d } p[j] = v } print $0, m }'
}
"$SWARMIK" solve --solver hybrid --quiet "$OUT/path_targets.csv" | with_steps > "$OUT/path_cold.csv"
"$SWARMIK" solve --solver hybrid --quiet --follow --init 45,0,45,0,45,0,0 "$OUT/path_targets.csv" |
    with_steps > "$OUT/path_follow.csv"
# summary: points, ok, largest step, median and p90 time (us), mean evaluations
{
    echo "mode,points,ok,max_step_deg,median_time_us,p90_time_us,mean_evaluations"
    for mode in cold follow; do
        f="$OUT/path_$mode.csv"
        awk -F, -v m="$mode" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
            { n++; ok += $(c["status"]) == "ok"; s = $(c["step_deg"]) + 0; if (s > mx) mx = s
              ev += $(c["evaluations"]); print 1e6 * $(c["compute_time_s"]) > "/dev/stderr" }
            END { printf "%s,%d,%d,%.6g,", m, n, ok, mx; printf "%.6g\n", ev / n }' "$f" 2>"$OUT/path_times.tmp" |
        { IFS=, read -r mm n ok mx ev
          sort -g "$OUT/path_times.tmp" | awk -v mm="$mm" -v n="$n" -v ok="$ok" -v mx="$mx" -v ev="$ev" \
              '{ t[NR] = $1 } END { printf "%s,%s,%s,%s,%.3g,%.3g,%s\n", mm, n, ok, mx, t[int((NR + 1) / 2)], t[int(0.9 * NR + 0.5)], ev }'; }
    done
} > "$OUT/path_summary.csv"
rm -f "$OUT/path_times.tmp"
cat "$OUT/path_summary.csv"
