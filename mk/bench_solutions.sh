#!/bin/sh
# mk/bench_solutions.sh SWARMIK WALLTIME [N] [SEED] [REPS] - make bench-solutions.
#
# 1. solve --solutions 16 on N random 6-D poses of the UR5 (against the UR family's closed form,
#    tests/cli/urik.awk: targets whose every closed-form answer was found, answers missing, answers
#    not the closed form's) and of the IRB 2400 and the iiwa 14 (answers per target only); the wall
#    time of the whole run against a plain solve of the same targets (the least of REPS runs),
#    and the same per target with the process's start-up taken off (a run on the first target
#    alone, subtracted: (T_N - T_1) / (N - 1)), which the plain solve's total is mostly made of.
# 2. timed paths: a 1 kHz 6-D path of 1000 rows (5-degree joint sines) on the iiwa 14 and the
#    Panda with --follow --dt 0.001 and the URDFs' velocity limits: rows ok, the largest
#    speed_ratio, the largest errors.
# 3. the spread on redundant arms: solve --solutions 8 on M random 6-D poses of the iiwa 14 and
#    the Panda: answers per target, the least distance between two answers of a target
#    (degrees, the --distinct measure), and on the iiwa 14 the covering radius against its
#    family enumerated apart (tests/cli/srs.awk, joint 3 on a 1-degree grid; tests/cli/spread.awk):
#    its median and largest, the median of farthest-point sampling's on the enumeration itself,
#    and the largest ratio to the lower bound of the optimum (at most 4 by Gonzalez's bound);
#    the time per target against a plain solve's, as in 1.
set -eu
S=${1:?usage: bench_solutions.sh SWARMIK WALLTIME [N] [SEED] [REPS] [M]}
W=${2:?usage: bench_solutions.sh SWARMIK WALLTIME [N] [SEED] [REPS] [M]}
N=${3:-1000} SEED=${4:-7} REPS=${5:-3} M=${6:-200}
HERE=$(cd "$(dirname "$0")/.." && pwd)
T=$(mktemp -d "${TMPDIR:-/tmp}/swarmik-bench-sol.XXXXXX")
trap 'rm -rf "$T"' EXIT INT TERM
least() { # FILE CMD...: the least wall time of REPS runs of CMD (stdout to FILE)
    best="" out=$1
    shift
    for _ in $(seq "$REPS"); do
        "$W" "$T/w" "$@" >"$out.out"
        t=$(cat "$T/w"); best=$(awk -v a="$best" -v b="$t" 'BEGIN { print (a == "" || b < a) ? b : a }')
    done
    echo "$best"
}
echo "== solutions: $N random 6-D poses per arm, seed $SEED; solve --solver hybrid --solutions 16; wall times: the least of $REPS runs"
echo "arm,targets,answers_per_target,complete_vs_closed_form,missing,extra,plain_s,solutions_s,ratio,plain_us_per_target,solutions_us_per_target,ratio_per_target"
for arm in "ur5 tool0" "irb2400 tool0" "iiwa14 iiwa_link_ee"; do
    set -- $arm
    R="-r $HERE/data/robots/$1.urdf --tip $2"
    # shellcheck disable=SC2086 # R is a word list on purpose
    "$S" sample -n "$N" --pose --seed "$SEED" $R | cut -d, -f1-8 >"$T/targets.csv"
    # shellcheck disable=SC2086
    plain=$(least "$T/plain" "$S" solve --solver hybrid $R --no-times "$T/targets.csv")
    # shellcheck disable=SC2086
    sol=$(least "$T/sol" "$S" solve --solver hybrid $R --no-times --solutions 16 "$T/targets.csv")
    head -2 "$T/targets.csv" >"$T/one.csv"
    # shellcheck disable=SC2086
    plain1=$(least "$T/plain1" "$S" solve --solver hybrid $R --no-times "$T/one.csv")
    # shellcheck disable=SC2086
    sol1=$(least "$T/sol1" "$S" solve --solver hybrid $R --no-times --solutions 16 "$T/one.csv")
    cmpf="-,-,-"
    if [ "$1" = ur5 ]; then
        awk -v yaw=180 -f "$HERE/tests/cli/urik.awk" "$T/targets.csv" >"$T/closed.csv"
        cmpf=$(awk -F, 'function ad(a) { a = a % 360; if (a > 180) a -= 360; if (a < -180) a += 360; return a < 0 ? -a : a }
            function far(id, a, b,   k, m, d) { m = 0; for (k = 1; k <= 6; k++) { d = ad(E[id, a, k] - F[id, b, k]); if (d > m) m = d } return m }
            FNR == 1 { f++; for (i = 1; i <= NF; i++) c[f, $i] = i; next }
            f == 1 { id = $1; n = ++ne[id]; for (k = 1; k <= 6; k++) E[id, n, k] = $(c[1, "q" k]); next }
            f == 2 && $(c[2, "status"]) == "ok" { id = $1; n = ++ns[id]; ids[id] = 1; for (k = 1; k <= 6; k++) F[id, n, k] = $(c[2, "q" k]) }
            END { for (id in ne) { miss = 0
                    for (a = 1; a <= ne[id]; a++) { hit = 0; for (b = 1; b <= ns[id]; b++) if (far(id, a, b) < 10) hit = 1; miss += !hit }
                    for (b = 1; b <= ns[id]; b++) { hit = 0; for (a = 1; a <= ne[id]; a++) if (far(id, a, b) < 1e-3) hit = 1; extra += !hit }
                    complete += !miss; missing += miss; total += ne[id] }
                  printf "%d/%d,%d of %d,%d\n", complete, length(ne), missing, total, extra }' "$T/closed.csv" "$T/sol.out")
    fi
    per=$(awk -F, 'NR > 1 { n[$1]++ } END { for (k in n) { t++; s += n[k] } printf "%.2f", s / t }' "$T/sol.out")
    awk -v a="$1" -v n="$N" -v per="$per" -v c="$cmpf" -v p="$plain" -v s="$sol" -v p1="$plain1" -v s1="$sol1" \
        'BEGIN { pt = (p - p1) / (n - 1) * 1e6; st = (s - s1) / (n - 1) * 1e6
                 printf "%s,%d,%s,%s,%.3f,%.3f,%.1fx,%.1f,%.1f,%s\n", a, n, per, c, p, s, s / p, pt, st,
                     (pt > 0 ? sprintf("%.1fx", st / pt) : "-") }'
done
echo "== timed paths: 1000 rows at 1 kHz, 5-degree joint sines, --follow --init --dt 0.001, the URDFs' velocity limits"
echo "arm,rows,ok,too_fast,max_speed_ratio,max_error_m,max_rot_error_rad"
for arm in "iiwa14 iiwa_link_ee" "panda panda_hand"; do
    set -- $arm
    R="-r $HERE/data/robots/$1.urdf --tip $2"
    awk 'BEGIN { pi = atan2(0, -1); split("10 40 -10 -60 20 50 30", c, " ")
        printf "id"; for (j = 1; j <= 7; j++) printf ",q%d", j; print ""
        for (i = 0; i < 1000; i++) { printf "%d", i + 1
            for (j = 1; j <= 7; j++) printf ",%.9f", c[j] + 5 * sin(2 * pi * i / 1000 * (1 + j / 7) + j); print "" } }' >"$T/q.csv"
    # shellcheck disable=SC2086
    "$S" fk $R --pose "$T/q.csv" >"$T/p.csv"
    # shellcheck disable=SC2086
    "$S" solve --solver hybrid $R --no-times --follow --init "$(sed -n 2p "$T/q.csv" | cut -d, -f2-)" \
        --dt 0.001 "$T/p.csv" >"$T/o.csv"
    awk -F, -v a="$1" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
        { n[$(c["status"])]++; r = $(c["speed_ratio"]) + 0; if (r > m) m = r
          e = $(c["error_m"]) + 0; if (e > em) em = e; e = $(c["rot_error_rad"]) + 0; if (e > er) er = e }
        END { printf "%s,%d,%d,%d,%.4f,%.3g,%.3g\n", a, NR - 1, n["ok"], n["too_fast"], m, em, er }' "$T/o.csv"
done
echo "== spread: $M random 6-D poses per arm, seed $SEED; solve --solver hybrid --solutions 8; distances in degrees; wall times: the least of $REPS runs"
echo "arm,targets,answers_per_target,min_pair_deg,cover_median_deg,cover_max_deg,fps_cover_median_deg,cover_over_lower_max,plain_us_per_target,solutions_us_per_target,ratio_per_target"
for arm in "iiwa14 iiwa_link_ee" "panda panda_hand"; do
    set -- $arm
    R="-r $HERE/data/robots/$1.urdf --tip $2"
    # shellcheck disable=SC2086
    "$S" sample -n "$M" --pose --seed "$SEED" $R | cut -d, -f1-8 >"$T/targets.csv"
    head -2 "$T/targets.csv" >"$T/one.csv"
    # shellcheck disable=SC2086
    plain=$(least "$T/plain" "$S" solve --solver hybrid $R --no-times "$T/targets.csv")
    # shellcheck disable=SC2086
    plain1=$(least "$T/plain1" "$S" solve --solver hybrid $R --no-times "$T/one.csv")
    # shellcheck disable=SC2086
    sol=$(least "$T/sol" "$S" solve --solver hybrid $R --no-times --solutions 8 "$T/targets.csv")
    # shellcheck disable=SC2086
    sol1=$(least "$T/sol1" "$S" solve --solver hybrid $R --no-times --solutions 8 "$T/one.csv")
    if [ "$1" = iiwa14 ]; then
        awk -v urdf="$HERE/data/robots/iiwa14.urdf" -v tip="$2" -v mode=family -v grid=1 \
            -f "$HERE/tests/cli/srs.awk" "$T/targets.csv" >"$T/family.csv"
    else
        echo "id,q1,q2,q3,q4,q5,q6,q7" >"$T/family.csv" # no enumeration: distances alone
    fi
    awk -F, -v n=7 -f "$HERE/tests/cli/spread.awk" "$T/family.csv" "$T/sol.out" |
        awk -F, -v a="$1" -v m="$M" -v p="$plain" -v p1="$plain1" -v s="$sol" -v s1="$sol1" -v fam="$( [ "$1" = iiwa14 ] && echo 1 || echo 0)" '
        function median(v, k,   i, j, t) { for (i = 2; i <= k; i++) { t = v[i]; for (j = i - 1; j >= 1 && v[j] > t; j--) v[j + 1] = v[j]; v[j + 1] = t }
            return k % 2 ? v[(k + 1) / 2] : (v[k / 2] + v[k / 2 + 1]) / 2 }
        NR > 1 { t++; ans += $2; if (t == 1 || $3 < mp) mp = $3; c[t] = $5; f[t] = $6; if ($5 > cm) cm = $5
                 r = $7 > 0 ? $5 / $7 : 0; if (r > rm) rm = r }
        END { pt = (p - p1) / (m - 1) * 1e6; st = (s - s1) / (m - 1) * 1e6
              if (fam) printf "%s,%d,%.2f,%.1f,%.1f,%.1f,%.1f,%.2f,", a, t, ans / t, mp, median(c, t), cm, median(f, t), rm
              else printf "%s,%d,%.2f,%.1f,-,-,-,-,", a, t, ans / t, mp
              printf "%.1f,%.1f,%s\n", pt, st, (pt > 0 ? sprintf("%.1fx", st / pt) : "-") }'
done
