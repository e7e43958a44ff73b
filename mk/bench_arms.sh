#!/bin/sh
# mk/bench_arms.sh SWARMIK KDL_POSE N SEED REPS [ARM...] - every preset arm, every kind of
# target: swarmik's hybrid beside Orocos KDL's LMA with restarts, the tail included.
#
# For each arm of data/robots (iiwa14, panda, ur5, irb2400, baxter; or the ARMs named):
#   6d    N random reachable 6-D targets (`swarmik sample --pose`: FK of uniform joint
#         vectors within the limits);
#   near  N/5 near-limit 6-D targets: FK (`swarmik fk --pose`) of joint vectors with every
#         joint in the outer 5 % of its range (the side drawn at random);
#   3d    N random reachable position targets (`swarmik sample`).
# Each set is solved by `swarmik solve --solver hybrid` with default options REPS times
# (the answers are the same bits every time; a target's time is the least of the REPS
# compute_time_s, the solve alone; half the runs before KDL's, half after, so that one
# burst of other load on the machine does not meet them all) and, when KDL_POSE is built,
# by src/tools/kdl_pose.cpp
# (LMA, random restarts, 5 ms budget per target, KDL::epsilon 1e-15, exact errors; each
# restart runs REPS times from its start and counts its least time, the budget is spent by
# the sum of these with no restart running past it, and the sum is the target's time).  Success:
# 1e-9 m and 1e-9 rad (3d: 1e-9 m) within the limits (swarmik: status ok; KDL: exact
# errors).  swarmik's 6d and near answers are checked again by KDL's FK (kdl_check rows).
# FK passes: swarmik's evaluations column; KDL's iterations + 1 per restart.
# Prints CSV: arm,set,solver,targets,ok,median_us,mean_us,p99_us,max_us,
#             median_passes,mean_passes,p99_passes,max_passes
# and per arm and set the share of targets on which KDL was faster (solver slower_than_kdl,
# ok column) and KDL's check of swarmik's answers (solver kdl_check: targets, ok, worst m,
# worst rad, within limits).  mk/perf_doc.sh turns it into docs/performance.md's table.
set -u
S=${1:?usage: bench_arms.sh SWARMIK KDL_POSE N SEED REPS [ARM...]}
K=${2:-}
N=${3:-1000}
SEED=${4:-1}
REPS=${5:-5}
shift 5 2>/dev/null || shift $#
ARMS=${*:-iiwa14 panda ur5 irb2400 baxter}
T=$(mktemp -d "${TMPDIR:-/tmp}/swarmik-bench-arms.XXXXXX")
trap 'rm -rf "$T"' EXIT INT TERM
export LC_ALL=C
[ -n "$K" ] && [ -x "$K" ] || K=

# stats FILE: median, mean, p99, max of column 1 and of column 2 (lines "us passes")
stats() {
    awk '{ n++; a[n] = $1; b[n] = $2; sa += $1; sb += $2 }
        function srt(v, m,   i, j, x) { for (i = 2; i <= m; i++) { x = v[i]; for (j = i - 1; j >= 1 && v[j] > x; j--) v[j + 1] = v[j]; v[j + 1] = x } }
        function fig(v, m, s,   p) { p = int(0.99 * m + 0.999999); if (p < 1) p = 1
            return sprintf("%.1f,%.1f,%.1f,%.1f", m % 2 ? v[(m + 1) / 2] : (v[m / 2] + v[m / 2 + 1]) / 2, s / m, v[p], v[m]) }
        END { if (n == 0) exit 1; srt(a, n); srt(b, n); printf "%s,%s\n", fig(a, n, sa), fig(b, n, sb) }' "$1"
}

# near_targets ROBOTARGS COUNT SEED: joint vectors in the outer 5 % of every range, as id,q1..qN
near_targets() {
    # shellcheck disable=SC2086
    "$S" robot $1 | awk -F, -v n="$2" -v seed="$3" '
        /^#/ || /^frame,/ || /^a,/ { next }
        NF >= 6 { m++; lo[m] = $5; hi[m] = $6 }
        END { srand(seed); printf "id"; for (j = 1; j <= m; j++) printf ",q%d", j; print ""
              for (i = 1; i <= n; i++) { printf "%d", i
                  for (j = 1; j <= m; j++) { w = 0.05 * (hi[j] - lo[j]) * rand()
                      printf ",%.17g", rand() < 0.5 ? lo[j] + w : hi[j] - w }
                  print "" } }'
}

# ours_runs NAME FILE ROBOTARGS FROM TO: swarmik's solves FROM..TO-1 of the REPS
ours_runs() {
    r=$4
    while [ "$r" -lt "$5" ]; do
        # shellcheck disable=SC2086
        "$S" solve --solver hybrid -q $3 "$2" >"$T/$1.$r.out" || return 1
        r=$((r + 1))
    done
}

# ours_collect NAME: per target "least_us passes", the ok count, from every run
ours_collect() {
    cp "$T/$1.0.out" "$T/$1.out"
    for f in "$T/$1".[0-9]*.out; do
        awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
            { print $(c["id"]), 1e6 * $(c["compute_time_s"]), $(c["evaluations"]), $(c["status"]) == "ok" }' "$f"
    done | awk '{ if (!($1 in t) || $2 < t[$1]) t[$1] = $2; p[$1] = $3; ok[$1] = $4; if (!($1 in o)) o[$1] = ++n }
        END { for (id in o) printf "%d %s %s %d\n", o[id], t[id], p[id], ok[id] }' | sort -n >"$T/$1.per"
}

# row ARM SET SOLVER PERFILE: the CSV line of a per-target file "index us passes ok"
row() {
    awk '{ print $2, $3 }' "$4" >"$T/cols"
    okp=$(awk '{ n++; ok += $4 } END { printf "%.1f%%", 100 * ok / n }' "$4")
    echo "$1,$2,$3,$(wc -l <"$4" | tr -d ' '),$okp,$(stats "$T/cols")"
}

# one_set ARM SET TARGETS ROBOTARGS KDLARGS KDLFLAGS
one_set() {
    half=$(((REPS + 1) / 2))
    ours_runs "$1.$2" "$3" "$4" 0 "$half" || { echo "bench_arms: $1 $2: swarmik solve failed" >&2; return 1; }
    if [ -n "$K" ]; then
        # shellcheck disable=SC2086
        "$K" $5 "$3" --seed "$SEED" --reps "$REPS" --times "$T/$1.$2.kdlt" $6 >/dev/null || return 1
    fi
    ours_runs "$1.$2" "$3" "$4" "$half" "$REPS" || { echo "bench_arms: $1 $2: swarmik solve failed" >&2; return 1; }
    ours_collect "$1.$2"
    row "$1" "$2" swarmik_hybrid "$T/$1.$2.per"
    [ -n "$K" ] || return 0
    tr ',' ' ' <"$T/$1.$2.kdlt" >"$T/$1.$2.kper"
    row "$1" "$2" kdl_lma_restarts "$T/$1.$2.kper"
    awk 'NR == FNR { k[$1] = $2; next } { n++; s += k[$1] < $2 } END { printf "%.1f%%\n", 100 * s / n }' \
        "$T/$1.$2.kper" "$T/$1.$2.per" | sed "s/^/$1,$2,slower_than_kdl,,/"
    # shellcheck disable=SC2086
    "$K" $5 "$3" --check "$T/$1.$2.out" $6 | sed "s/^kdl_check,/$1,$2,kdl_check,/"
}

echo "arm,set,solver,targets,ok,median_us,mean_us,p99_us,max_us,median_passes,mean_passes,p99_passes,max_passes"
for a in $ARMS; do
    case $a in
        iiwa14) chain="iiwa_link_0 iiwa_link_ee_kuka" ;;
        panda) chain="panda_link0 panda_link8" ;;
        ur5 | irb2400) chain="base_link tool0" ;;
        baxter) chain="base right_hand" ;;
        *) echo "bench_arms: unknown arm $a" >&2; exit 2 ;;
    esac
    u=data/robots/$a.urdf
    set -- $chain
    rargs="--robot $u --base $1 --tip $2"
    kargs="$u $1 $2"
    # shellcheck disable=SC2086
    "$S" sample -n "$N" --seed "$SEED" --pose $rargs >"$T/$a.6d.csv" || exit 1
    one_set "$a" 6d "$T/$a.6d.csv" "$rargs" "$kargs" "" || exit 1
    near_targets "$rargs" $((N / 5)) "$SEED" >"$T/$a.nearq.csv"
    # shellcheck disable=SC2086
    "$S" fk --pose $rargs "$T/$a.nearq.csv" >"$T/$a.near.csv" || exit 1
    one_set "$a" near "$T/$a.near.csv" "$rargs" "$kargs" "" || exit 1
    # shellcheck disable=SC2086
    "$S" sample -n "$N" --seed "$SEED" $rargs >"$T/$a.3d.csv" || exit 1
    one_set "$a" 3d "$T/$a.3d.csv" "$rargs" "$kargs" --position || exit 1
done
