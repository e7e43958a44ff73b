#!/bin/sh
# mk/bench_prefer.sh SWARMIK [N] [SEED] [REPS] - make bench-prefer: --prefer nearest against
# --prefer none on 6-D targets of the 7-DOF arms (the iiwa 14, the Panda).
#
# N random poses per arm (swarmik sample --pose), each row started 30 degrees off its sampled
# angles in every joint (+-30, the side that stays within the limits), solved by the hybrid
# with --row-starts at 1e-9 m and 1e-9 rad.  Per mode: rows ok, the largest errors, the median
# dq_deg (the largest joint change from the start) and the median distance from the start
# (sqrt(sum dq^2), degrees), the median and mean time per row (each row's least
# compute_time_s over REPS interleaved runs of the two modes, whose answers must be the same
# bits) and FK passes per row; then the ratios nearest / none.  The docs' copy:
# make bench-prefer > build/bench-prefer.out && sh mk/readme_prefer_block.sh build/bench-prefer.out
set -eu
S=${1:?usage: bench_prefer.sh SWARMIK [N] [SEED] [REPS]}
N=${2:-1000} SEED=${3:-7} REPS=${4:-5}
HERE=$(cd "$(dirname "$0")/.." && pwd)
T=$(mktemp -d "${TMPDIR:-/tmp}/swarmik-bench-prefer.XXXXXX")
trap 'rm -rf "$T"' EXIT INT TERM
echo "== preferences: $N random 6-D poses per arm, seed $SEED, starts 30 degrees off in every joint; hybrid --row-starts, 1e-9 m and rad; times: each row's least of $REPS runs"
echo "arm,prefer,targets,ok_1e-9,max_error_m,max_rot_error_rad,median_dq_deg,median_dist_deg,median_us,mean_us,fk_passes"
for arm in "iiwa14 iiwa_link_ee" "panda panda_hand"; do
    set -- $arm
    R="-r $HERE/data/robots/$1.urdf --tip $2"
    # shellcheck disable=SC2086 # R is a word list on purpose
    "$S" robot $R | awk -F, '!/^#/ && $1 != "frame" && $1 != "a" { print $5 "," $6 }' >"$T/limits"
    # shellcheck disable=SC2086
    "$S" sample -n "$N" --pose --seed "$SEED" $R >"$T/s.csv"
    awk -F, -v seed="$SEED" 'NR == FNR { lo[FNR] = $1; hi[FNR] = $2; nj = FNR; next }
        FNR == 1 { srand(seed); print; next }
        { printf "%s", $1; for (i = 2; i <= 8; i++) printf ",%s", $i
          for (j = 1; j <= nj; j++) { q = $(8 + j); s = rand() < 0.5 ? -30 : 30
              v = q + s; if (v < lo[j] || v > hi[j]) v = q - s; printf ",%.9f", v }
          print "" }' "$T/limits" "$T/s.csv" >"$T/starts.csv"
    for k in $(seq "$REPS"); do
        for p in none nearest; do
            # shellcheck disable=SC2086
            "$S" solve --solver hybrid $R --row-starts --prefer $p --tol 1e-9 --tol-rot 1e-9 \
                "$T/starts.csv" >"$T/$p.$k"
        done
    done
    for p in none nearest; do
        # every run's answers are the same bits (the columns before the times)
        cut -d, -f1-21 "$T/$p.1" >"$T/a1"
        for k in $(seq 2 "$REPS"); do
            cut -d, -f1-21 "$T/$p.$k" >"$T/ak"
            cmp -s "$T/a1" "$T/ak" || { echo "bench_prefer: run $k of --prefer $p answered differently" >&2; exit 1; }
        done
        # shellcheck disable=SC2046 # the run files, one word each
        awk -F, -v arm="$1" -v p="$p" '
            FNR == 1 { delete c; for (i = 1; i <= NF; i++) c[$i] = i; f++; next }
            f == 1 { for (j = 1; ("q" j) in c; j++) st[FNR - 1, j] = $(c["q" j]); next }
            { t = $(c["compute_time_s"]) * 1e6; r = FNR - 1
              if (f == 2 || t < best[r]) best[r] = t
              if (f > 2) next
              n++; ok += $(c["status"]) == "ok"
              e = $(c["error_m"]) + 0; if (e > em) em = e; e = $(c["rot_error_rad"]) + 0; if (e > er) er = e
              dq[n] = $(c["dq_deg"]) + 0; fk += $(c["evaluations"])
              s = 0; for (j = 1; ("q" j) in c; j++) { d = $(c["q" j]) - st[r, j]; s += d * d } dist[n] = sqrt(s) }
            function median(a, m,   i, j, x) { for (i = 2; i <= m; i++) { x = a[i]; for (j = i - 1; j >= 1 && a[j] > x; j--) a[j + 1] = a[j]; a[j + 1] = x }
                return m % 2 ? a[(m + 1) / 2] : (a[m / 2] + a[m / 2 + 1]) / 2 }
            END { for (r = 1; r <= n; r++) { tt[r] = best[r]; sum += best[r] }
                  printf "%s,%s,%d,%.1f%%,%.3g,%.3g,%.2f,%.2f,%.2f,%.2f,%.1f\n", arm, p, n, 100 * ok / n, em, er,
                      median(dq, n), median(dist, n), median(tt, n), sum / n, fk / n }' \
            "$T/starts.csv" $(for k in $(seq "$REPS"); do echo "$T/$p.$k"; done) >"$T/row.$p"
        cat "$T/row.$p"
    done
    awk -F, -v arm="$1" 'NR == 1 { dq = $7; d = $8; t = $9; tm = $10; next }
        { printf "%s: nearest / none: median dq_deg %.3f, median distance %.3f, median time %.2fx, mean time %.2fx\n", arm, $7 / dq, $8 / d, $9 / t, $10 / tm }' \
        "$T/row.none" "$T/row.nearest" >>"$T/ratios"
done
cat "$T/ratios"
