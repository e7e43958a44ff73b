#!/bin/sh
# mk/bench_reach.sh SWARMIK KDL_POSE STEP K SAMPLE OUT - a reachability map of the KUKA
# iiwa 14 (data/robots/iiwa14.urdf, tip iiwa_link_ee) at STEP metres with K orientations,
# measured (make bench-reach writes docs/reach.md's tables from OUT with mk/reach_doc.sh):
#   map       one process, REACH_ATTEMPTS hybrid attempts a pose (default 4, reach's
#             default budget): wall time,
#             poses, reached, poses per second, peak memory (max RSS)
#   shards    the same map as two parts with GNU parallel -j2 (this machine's 2 cores),
#             merged; compared byte for byte with one process
#   budget4   the map at 4x the budget (--iters 4 REACH_ATTEMPTS): wall time, reached, and how many
#             voxels' index differ from the 1x map
#   memory    the map at 2 STEP: its peak memory beside the map's (flat in the size)
#   fine      with REACH_FINE=1 also the map at STEP / 2, in two shards (minutes)
#   sample    every SAMPLE-th voxel (--part 1/SAMPLE): its poses (--poses) solved by
#             reach (the map's way), by `swarmik solve --solver hybrid --iters A` (the
#             same poses one at a time, cold: per-pose times) and by Orocos KDL's LMA
#             with random restarts and a 5 ms budget (KDL_POSE, src/tools/kdl_pose.cpp;
#             "" or missing: skipped), per-pose median/mean/p99/max microseconds
# OUT gets key,value lines.  One run each (a map is minutes): read the ratios.
set -eu
S=${1:?usage: bench_reach.sh SWARMIK KDL_POSE STEP K SAMPLE OUT}
KDL=${2-}
STEP=${3:-0.1}
K=${4:-50}
SAMPLE=${5:-40}
OUT=${6:?usage: bench_reach.sh SWARMIK KDL_POSE STEP K SAMPLE OUT}
ATT=${REACH_ATTEMPTS:-4}
ATT4=$((4 * ATT))
URDF=data/robots/iiwa14.urdf
ARM="--robot $URDF --tip iiwa_link_ee"
T=$(mktemp -d "${TMPDIR:-/tmp}/swarmik-bench-reach.XXXXXX")
trap 'rm -rf "$T"' EXIT
trap 'exit 130' INT
trap 'exit 143' TERM
: >"$OUT"
put() { echo "$1,$2" >>"$OUT"; echo "  $1: $2"; }
now() { date +%s.%N; }
# timed NAME FILE CMD... : CMD's stdout into FILE; its wall seconds and max RSS (KiB)
# into NAME_s, NAME_kb
timed() {
    name=$1 file=$2
    shift 2
    t0=$(now)
    /usr/bin/time -f %M -o "$T/rss" "$@" >"$file"
    t1=$(now)
    put "${name}_s" "$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }')"
    put "${name}_kb" "$(tail -1 "$T/rss")"
}
sums() { awk -F, 'NR > 1 { r += $4; t += $5; if ($5 > 0) v++; n++ } END { printf "%d,%d,%d,%d\n", n, v, t, r }' "$1"; }

put step "$STEP"
put sample_every "$SAMPLE"
put orientations "$K"
put attempts "$ATT"
put attempts4 "$ATT4"
put env "$(date -u '+%Y-%m-%d %H:%M UTC'), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "== reach: the iiwa 14 at $STEP m, $K orientations"
timed map "$T/map.csv" "$S" reach $ARM --step "$STEP" -k "$K" -q --iters "$ATT"
IFS=, read -r vox solved tried reached <<EOF
$(sums "$T/map.csv")
EOF
put voxels "$vox"
put voxels_solved "$solved"
put poses "$tried"
put reached "$reached"
put map_poses_per_s "$(awk -v p="$tried" -v s="$(grep '^map_s,' "$OUT" | cut -d, -f2)" 'BEGIN { printf "%.0f", p / s }')"

echo "== two shards (parallel -j2)"
if command -v parallel >/dev/null 2>&1; then
    t0=$(now)
    parallel --will-cite -j2 "$S reach $ARM --step $STEP -k $K -q --iters $ATT --part {}/2 > $T/part.{}.csv" ::: 1 2
    t1=$(now)
    put shards_s "$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }')"
    { head -1 "$T/part.1.csv"; for f in "$T/part.1.csv" "$T/part.2.csv"; do sed 1d "$f"; done | LC_ALL=C sort -t, -k1,1g -k2,2g -k3,3g; } >"$T/merged.csv"
    if cmp -s "$T/merged.csv" "$T/map.csv"; then put shards_same_bytes yes; else put shards_same_bytes NO; fi
    put shards_poses_per_s "$(awk -v p="$tried" -v s="$(grep '^shards_s,' "$OUT" | cut -d, -f2)" 'BEGIN { printf "%.0f", p / s }')"
else
    put shards_s skipped
fi

echo "== 4x budget (--iters $ATT4)"
timed budget4 "$T/map4.csv" "$S" reach $ARM --step "$STEP" -k "$K" -q --iters "$ATT4"
put budget4_reached "$(sums "$T/map4.csv" | cut -d, -f4)"
put budget4_voxels_changed "$(paste -d, "$T/map.csv" "$T/map4.csv" | awk -F, 'NR > 1 && $6 != $12 { n++ } END { print n + 0 }')"
put budget4_largest_change "$(paste -d, "$T/map.csv" "$T/map4.csv" | awk -F, 'NR > 1 { d = $12 - $6; if (d < 0) d = -d; if (d > m) m = d } END { printf "%.2f", m }')"

echo "== memory: the map at twice the step"
STEP2=$(awk -v s="$STEP" 'BEGIN { print 2 * s }')
timed coarse "$T/coarse.csv" "$S" reach $ARM --step "$STEP2" -k "$K" -q --iters "$ATT"
put coarse_voxels "$(sums "$T/coarse.csv" | cut -d, -f1)"

if [ "${REACH_FINE:-0}" = 1 ]; then
    STEPH=$(awk -v s="$STEP" 'BEGIN { print s / 2 }')
    echo "== the map at $STEPH m, two shards"
    t0=$(now)
    parallel --will-cite -j2 "$S reach $ARM --step $STEPH -k $K -q --iters $ATT --part {}/2 > $T/fine.{}.csv" ::: 1 2
    t1=$(now)
    put fine_step "$STEPH"
    put fine_s "$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }')"
    put fine_poses "$(cat "$T/fine.1.csv" "$T/fine.2.csv" | awk -F, '$1 != "x" { t += $5 } END { print t }')"
    rm -f "$T"/fine.*.csv
fi

echo "== a sample: every ${SAMPLE}th voxel (--part 1/$SAMPLE), the same poses three ways"
timed sample_reach "$T/sample.csv" "$S" reach $ARM --step "$STEP" -k "$K" -q --iters "$ATT" --part 1/"$SAMPLE" --poses "$T/poses.csv"
put sample_poses "$(sums "$T/sample.csv" | cut -d, -f3)"
put sample_reach_reached "$(sums "$T/sample.csv" | cut -d, -f4)"
"$S" solve --solver hybrid --iters "$ATT" $ARM "$T/poses.csv" >"$T/solve.csv"
awk -F, 'NR == 1 { for (k = 1; k <= NF; k++) c[$k] = k; next }
    { print $c["compute_time_s"] * 1e6, ($c["status"] == "ok") }' "$T/solve.csv" | sort -g |
    awk '{ n++; us[n] = $1; s += $1; ok += $2 }
    END { med = n % 2 ? us[(n + 1) / 2] : (us[n / 2] + us[n / 2 + 1]) / 2
          p = int(0.99 * n + 0.999999); if (p < 1) p = 1
          printf "sample_solve_reached,%d\nsample_solve_us,%.1f / %.1f / %.1f / %.1f\nsample_solve_mean_us,%.1f\n", ok, med, s / n, us[p], us[n], s / n }' >>"$OUT"
if [ -n "$KDL" ] && [ -x "$KDL" ]; then
    "$KDL" "$URDF" iiwa_link_0 iiwa_link_ee "$T/poses.csv" --budget-ms 5 >"$T/kdl.out"
    # kdl_lma_restarts_6d,targets,ok,median_us,mean_us,p99_us,max_us,...
    awk -F, '{ printf "sample_kdl_reached,%.0f\nsample_kdl_us,%s / %s / %s / %s\nsample_kdl_mean_us,%s\n", $2 * $3 / 100, $4, $5, $6, $7, $5 }' "$T/kdl.out" >>"$OUT"
else
    put sample_kdl_us skipped
fi
grep '^sample_' "$OUT" | sed 's/^/  /'
