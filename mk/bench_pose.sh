#!/bin/sh
# mk/bench_pose.sh SWARMIK KDL_POSE N SEED - 6-D pose targets: swarmik's hybrid beside KDL.
#
# For the paper's arm and each preset arm (data/robots), N random reachable 6-D targets
# (`swarmik sample --pose`: FK of uniform joint vectors within the limits) are solved by
# `swarmik solve --solver hybrid` (its per-row compute_time_s: the solve alone, no CSV) and,
# when KDL_POSE is given and built, by Orocos KDL's LMA with all six task weights and random
# restarts within a 5 ms budget per target (src/tools/kdl_pose.cpp) on the same file.
# Success: 1e-9 m and 1e-9 rad within the joint limits (swarmik: status ok; KDL: the exact
# errors).  Prints one CSV block; the last column of the ratio rows is KDL's median over ours.
set -u
S=${1:?usage: bench_pose.sh SWARMIK KDL_POSE N SEED}
K=${2:-}
N=${3:-1000}
SEED=${4:-1}
T=$(mktemp -d "${TMPDIR:-/tmp}/swarmik-bench-pose.XXXXXX")
trap 'rm -rf "$T"' EXIT INT TERM
echo "arm,solver,targets,ok_1e-9,median_us,mean_us,p99_us,max_us (KDL rows: then its FK passes)"
# arm NAME ROBOTFILE URDF BASE TIP
arm() {
    robot=""; [ -n "$2" ] && robot="--robot $2"
    # shellcheck disable=SC2086
    "$S" sample -n "$N" --seed "$SEED" --pose $robot > "$T/$1.csv" || return
    # shellcheck disable=SC2086
    "$S" solve --solver hybrid -q $robot "$T/$1.csv" > "$T/$1.out" || return
    awk -F, -v arm="$1" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
        { n++; ok += $(c["status"]) == "ok"; us[n] = 1e6 * $(c["compute_time_s"]); sum += us[n] }
        END { # insertion sort is enough for a few thousand rows
              for (i = 2; i <= n; i++) { v = us[i]; for (j = i - 1; j >= 1 && us[j] > v; j--) us[j + 1] = us[j]; us[j + 1] = v }
              med = n % 2 ? us[(n + 1) / 2] : (us[n / 2] + us[n / 2 + 1]) / 2
              p = int(0.99 * n + 0.999999); if (p < 1) p = 1
              printf "%s,swarmik_hybrid,%d,%.1f%%,%.1f,%.1f,%.1f,%.1f\n", arm, n, 100 * ok / n, med, sum / n, us[p], us[n] }' \
        "$T/$1.out" | tee "$T/$1.ours"
    [ -n "$K" ] && [ -x "$K" ] || return 0
    if [ -n "$3" ]; then "$K" "$3" "$4" "$5" "$T/$1.csv" --seed "$SEED"; else "$K" --paper "$T/$1.csv" --seed "$SEED"; fi |
        sed "s/^kdl_lma_restarts_6d,/$1,kdl_lma_restarts_6d,/" | tee "$T/$1.kdl"
    awk -F, 'FNR == 1 && NR == 1 { ours = $5; arm = $1 } NR == 2 { printf "%s,kdl_median_over_swarmik,,,%.1fx,,,\n", arm, $5 / ours }' \
        "$T/$1.ours" "$T/$1.kdl"
}
arm paper "" "" "" ""
arm iiwa14 data/robots/iiwa14.csv data/robots/iiwa14.urdf iiwa_link_0 iiwa_link_ee_kuka
arm panda data/robots/panda.csv data/robots/panda.urdf panda_link0 panda_link8
