#!/bin/sh
# mk/bench_solutions_kdl.sh SOLUTIONS_BENCH KDL_POSE [N] [REPS] [SEEDS] - make bench-solutions-kdl.
#
# On the UR5 and the IRB 2400, N random 6-D targets (the FK of joint samples within the limits,
# written by solutions_bench): swarmik's solution set (at most 16 answers, the defaults of
# solutions.h, as solve --solutions 16) and a single solve, timed per target (the least of REPS
# runs); KDL's LMA from SEEDS random seeds per target, its answers within 1e-9 m and rad and
# within the limits clustered by the same rule (10 degrees, modulo 360).  Prints per arm: the
# targets whose swarmik set holds every KDL answer (some joint within 10 degrees modulo 360 of
# it), the KDL answers missing from swarmik's sets and swarmik's answers KDL did not find, the
# answers per target of each, and microseconds per target (median / mean / p99 / max) of the
# single solve, the set and KDL's SEEDS solves, with the ratios of the medians.
set -eu
SB=${1:?usage: bench_solutions_kdl.sh SOLUTIONS_BENCH KDL_POSE [N] [REPS] [SEEDS]}
K=${2:?usage: bench_solutions_kdl.sh SOLUTIONS_BENCH KDL_POSE [N] [REPS] [SEEDS]}
N=${3:-1000} REPS=${4:-3} SEEDS=${5:-50}
HERE=$(cd "$(dirname "$0")/.." && pwd)
T=$(mktemp -d "${TMPDIR:-/tmp}/swarmik-bench-solk.XXXXXX")
trap 'rm -rf "$T"' EXIT INT TERM
echo "== solutions vs KDL: $N random 6-D targets per arm; swarmik --solutions 16 (the least of $REPS runs) against KDL LMA from $SEEDS random seeds per target (answers within 1e-9 m and rad, within the limits), distinct: 10 degrees modulo 360"
echo "arm,targets,complete,complete_pct,kdl_missing_in_swarmik,swarmik_not_in_kdl,kdl_per_target,swarmik_per_target,single_us,solutions_us,kdl_us,solutions_over_single,kdl_over_solutions"
for arm in "ur5 base_link tool0" "irb2400 base_link tool0"; do
    # shellcheck disable=SC2086 # arm is a word list on purpose
    set -- $arm
    "$SB" --robot "$HERE/data/robots/$1.urdf" --base "$2" --tip "$3" --targets "$N" --reps "$REPS" \
        --out "$T/sw.csv" --targets-out "$T/t.csv" >"$T/sw.out"
    "$K" "$HERE/data/robots/$1.urdf" "$2" "$3" "$T/t.csv" --all "$SEEDS" --answers "$T/kdl.csv" >"$T/kdl.out"
    cmp=$(awk -F, -v n="$N" 'function ad(a,   t) { t = 2 * atan2(0, -1); a = a - t * int(a / t); if (a < 0) a = -a; return a > t / 2 ? t - a : a }
        function near(fa, ia, a, fb, b,   k, m, d) { m = 0; for (k = 1; k <= J; k++) { d = ad(Q[fa, ia, a, k] - Q[fb, ia, b, k]); if (d > m) m = d } return m < D }
        BEGIN { D = 10 * atan2(0, -1) / 180 }
        FNR == 1 { f++; J = NF - 2; next }
        { c = ++cnt[f, $1]; for (k = 1; k <= J; k++) Q[f, $1, c, k] = $(k + 2) }
        END { for (id = 1; id <= n; id++) { miss = 0
                for (a = 1; a <= cnt[2, id]; a++) { hit = 0; for (b = 1; b <= cnt[1, id]; b++) if (near(2, id, a, 1, b)) hit = 1; miss += !hit }
                for (b = 1; b <= cnt[1, id]; b++) { hit = 0; for (a = 1; a <= cnt[2, id]; a++) if (near(1, id, b, 2, a)) hit = 1; extra += !hit }
                complete += !miss; missing += miss; ks += cnt[2, id]; ss += cnt[1, id] }
              printf "%d,%.1f%%,%d,%d,%.2f,%.2f", complete, 100 * complete / n, missing, extra, ks / n, ss / n }' "$T/sw.csv" "$T/kdl.csv")
    awk -F, -v a="$1" -v n="$N" -v c="$cmp" 'FNR == NR { if ($1 == "single") s = $0; if ($1 == "solutions") o = $0; next }
        /^kdl_lma_all/ { k = $0 }
        END { split(s, S, ","); split(o, O, ","); split(k, K, ",")
              printf "%s,%d,%s,%s / %s / %s / %s,%s / %s / %s / %s,%s / %s / %s / %s,%.1fx,%.1fx\n", a, n, c,
                  S[5], S[6], S[7], S[8], O[5], O[6], O[7], O[8], K[5], K[6], K[7], K[8], O[5] / S[5], K[5] / O[5] }' \
        "$T/sw.out" "$T/kdl.out"
done
