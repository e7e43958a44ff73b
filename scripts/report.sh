#!/bin/sh
# scripts/report.sh - the demo's summary (stdout) and RESULTS/REPORT.md, from
# the CSV files scripts/demo.sh left in RESULTS.  Every number here is read
# from those files or computed by build/swarmik now; the paper's numbers are
# quoted from its Tables 2 and 3.
set -eu
OUT=${RESULTS:-results}
SWARMIK=${SWARMIK:-build/swarmik}
SEEDS=${SEEDS:-?}
POINT_SEEDS=${POINT_SEEDS:-?}
RUN_SEED=${RUN_SEED:-?}
TARGETS=${TARGETS:-data/targets100.csv}
ELAPSED=${ELAPSED:-?}
HERE=$(dirname "$0")
export LC_ALL=C

# stat FILE COLUMN [FILTER-AWK-EXPR] -> "median,p90,min,max,n" of that column
stat() {
    awk -F, -v want="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == want) c = i; next }
        c { print "all," $c }' "$1" | sort -t, -k2,2g | awk -f "$HERE/groupstats.awk" | cut -d, -f2-
}
field() { echo "$1" | cut -d, -f"$2"; }
# share FILE COLUMN LIMIT -> percentage of rows with COLUMN < LIMIT
share() {
    awk -F, -v want="$2" -v lim="$3" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == want) c = i; next }
        { n++; if ($c + 0 < lim + 0) k++ } END { printf "%.1f", n ? 100 * k / n : 0 }' "$1"
}
# spread of the per-seed medians of the 100-point error: "lo..hi"
seed_medians() {
    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next } { print $c["seed"] "," $c["error_m"] }' "$1" |
        sort -t, -k1,1n -k2,2g | awk -f "$HERE/groupstats.awk" | cut -d, -f2 | sort -g |
        awk 'NR == 1 { lo = $1 } { hi = $1 } END { printf "%.3g..%.3g", lo, hi }'
}
# dist "x y z" "x y z" -> Euclidean distance
dist() { echo "$1 $2" | awk '{ printf "%.3g", sqrt(($1-$4)^2 + ($2-$5)^2 + ($3-$6)^2) }'; }
fkpos() { "$SWARMIK" fk -- "$@" | awk -F, 'NR == 2 { print $1, $2, $3 }'; }

for s in abcr psoi; do
    f="$OUT/single_$s.csv"
    eval "${s}_err=\$(stat \"$f\" error_m)"
    eval "${s}_it=\$(stat \"$f\" best_iteration)"
    eval "${s}_sol=\$(stat \"$f\" solution_time_s)"
    eval "${s}_comp=\$(stat \"$f\" compute_time_s)"
done
for s in abc pso; do
    f="$OUT/single_$s.csv"
    eval "${s}_err=\$(stat \"$f\" error_m)"
    eval "${s}_it=\$(stat \"$f\" best_iteration)"
    eval "${s}_sol=\$(stat \"$f\" solution_time_s)"
    eval "${s}_comp=\$(stat \"$f\" compute_time_s)"
    eval "${s}_ev=\$(stat \"$f\" evaluations)"
    p="$OUT/points_$s.csv"
    eval "${s}_perr=\$(stat \"$p\" error_m)"
    eval "${s}_ptime=\$(stat \"$p\" compute_time_s)"
    eval "${s}_pshare=\$(share \"$p\" error_m 1e-6)"
    eval "${s}_pseeds=\$(seed_medians \"$p\")"
done
REP_ABC=$(awk -F, '$1 == "abc" { print $2 }' "$OUT/representative.csv")
REP_PSO=$(awk -F, '$1 == "pso" { print $2 }' "$OUT/representative.csv")
angle() {   # FILE ID JOINT -> angle in degrees, 3 decimals
    awk -F, -v id="$2" -v j="$3" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
        $c["id"] == id { printf "%.3f", $c["q" j]; exit }' "$1"
}

# The paper's angles checked against its own target with our FK (errata).
target=$(awk -F, 'NR == 2 { print $1, $2, $3 }' "$OUT/manual.csv")
paper_abc_err=$(dist "$target" "$(fkpos 101.190080691136 -9.51890813773679 -14.3155800174267 \
    -4.35578591323361 39.6787526304158 35.9420677837833 72.6774064516414)")
paper_pso_err=$(dist "$target" "$(fkpos 48.282 -6.758 47.497 34.208 50.654 -60.107 -30)")

g3() { awk -v v="$1" 'BEGIN { printf "%.3g", v }'; }
m() { g3 "$(field "$1" 1)"; }                                  # median
p90() { g3 "$(field "$1" 2)"; }
worst() { g3 "$(field "$1" 4)"; }
rng() { echo "$(g3 "$(field "$1" 3)")..$(g3 "$(field "$1" 4)")"; }  # min..max
mr() { echo "$(m "$1") [$(rng "$1")]"; }                       # median [min..max]
verdict=$(awk -v a="$(m "$abc_err")" -v p="$(m "$pso_err")" -v pa="$(m "$abc_perr")" -v pp="$(m "$pso_perr")" 'BEGIN {
    if (a + 0 < p + 0 && pa + 0 < pp + 0) print "yes"; else if (a + 0 > p + 0 && pa + 0 > pp + 0) print "no"; else print "mixed" }')
faster=$(awk -v a="$(m "$abc_comp")" -v p="$(m "$pso_comp")" 'BEGIN { print (a + 0 < p + 0) ? "ABC" : "PSO" }')
speed="$faster is the faster per solve here (median computation time on the single target: ABC $(m "$abc_comp") s, PSO $(m "$pso_comp") s; objective evaluations per solve: ABC $(field "$abc_ev" 1), PSO $(field "$pso_ev" 1))."
# How our medians sit against the paper's (a factor of 3 either way counts as "close to").
vs() { awk -v o="$1" -v p="$2" 'BEGIN { if (o + 0 < p / 3) print "far lower than"; else if (o + 0 > 3 * p) print "far higher than"; else print "close to" }'; }
vs_paper="Our ABC's median error is $(vs "$(m "$abc_err")" 4.75e-4) the paper's ABC (4.75e-04 m); our PSO's is $(vs "$(m "$pso_err")" 3.71e-3) the paper's PSO (3.71e-03 m)."
case $verdict in
yes) claim="Yes: ABC beats PSO here, as the paper claims: its median position error is lower on the single target (ABC $(m "$abc_err") m, PSO $(m "$pso_err") m) and over the 100 points (ABC $(m "$abc_perr") m, PSO $(m "$pso_perr") m). $vs_paper $speed" ;;
no) claim="No: ABC does not beat PSO here, so the paper's claim does not hold for these implementations at its settings. PSO's median position error is lower on the single target (PSO $(m "$pso_err") m, ABC $(m "$abc_err") m) and over the 100 points (PSO $(m "$pso_perr") m, ABC $(m "$abc_perr") m). $vs_paper $speed" ;;
*) claim="Mixed: ABC's median error is lower in one of the two studies and higher in the other (single target: ABC $(m "$abc_err") m, PSO $(m "$pso_err") m; 100 points: ABC $(m "$abc_perr") m, PSO $(m "$pso_perr") m). $speed" ;;
esac

# --- stdout summary ---------------------------------------------------------
row() { printf '%-24s %-30s %-30s %-10s %s\n' "$@"; }
row2() { printf '%-24s %-30s %s\n' "$@"; }
printf '\nswarmik demo: Dereli & Koker (2019) reproduced in %s s; files in %s/\n\n' "$ELAPSED" "$OUT"
printf 'single target (manual pose 45,0,45,0,45,0,0 deg): %s runs per solver, 500 iterations\n' "$SEEDS"
printf 'ours: median [min..max] over the runs\n'
row "" "ABC (NP=100)" "PSO (300 particles)" "paper ABC" "paper PSO"
row "position error (m)" "$(mr "$abc_err")" "$(mr "$pso_err")" "4.75e-04" "3.71e-03"
row "iteration of solution" "$(mr "$abc_it")" "$(mr "$pso_it")" "115" "311"
row "solution time (s)" "$(mr "$abc_sol")" "$(mr "$pso_sol")" "0.2087" "0.4768"
row "computation time (s)" "$(mr "$abc_comp")" "$(mr "$pso_comp")" "0.8884" "0.7612"
printf '\n100 points x %s seeds (%s solves per solver), pooled\n' "$POINT_SEEDS" "$(field "$abc_perr" 5)"
row2 "" "ABC" "PSO"
row2 "error median (m)" "$(m "$abc_perr")" "$(m "$pso_perr")"
row2 "error p90 (m)" "$(p90 "$abc_perr")" "$(p90 "$pso_perr")"
row2 "error worst (m)" "$(worst "$abc_perr")" "$(worst "$pso_perr")"
row2 "share under 1e-6 m" "$abc_pshare %" "$pso_pshare %"
row2 "time median (s)" "$(m "$abc_ptime")" "$(m "$pso_ptime")"
printf '\n%s\n\nReport: %s/REPORT.md\n' "$claim" "$OUT"

# The path study (scripts/path_study.sh): its summary as a table, when it ran.
path_section() {
    [ -r "$OUT/path_summary.csv" ] || return 0
    printf '\n## Paths: a 0.1 m circle, cold and with --follow (beyond the paper)\n\n'
    printf 'The tool traces a closed circle of %s points (radius 0.1 m in the x-z plane around the manual\n' \
        "$(awk -F, 'NR == 2 { print $2 }' "$OUT/path_summary.csv")"
    printf 'target), solved by the hybrid (1e-9 m) cold and with `--follow --init 45,0,45,0,45,0,0`\n'
    printf '(each row from the previous answer; `--prefer nearest`). step = the largest joint change from\n'
    printf 'one point to the next; time = each row'"'"'s compute_time_s (`path_cold.csv`, `path_follow.csv`).\n\n'
    printf '| mode | points | ok | largest step (deg) | median time (us) | p90 time (us) | mean evaluations |\n'
    printf '| --- | --- | --- | --- | --- | --- | --- |\n'
    awk -F, 'NR > 1 { printf "| %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, $3, $4, $5, $6, $7 }' "$OUT/path_summary.csv"
    printf '\nFigures: fig13_path_angles.png (cold: jumps; followed: smooth curves), fig14_path_time.png.\n'
}

# --- REPORT.md ----------------------------------------------------------------
rows_t2() {
    j=1
    for pm in "45|48.282|101.19" "0|-6.758|-9.52" "45|47.497|-14.32" "0|34.208|-4.356" \
              "45|50.654|39.68" "0|-60.107|35.94" "0|-30|72.68"; do
        man=${pm%%|*}; rest=${pm#*|}; ppso=${rest%%|*}; pabc=${rest#*|}
        echo "| θ$j | $man | $ppso | $pabc | $(angle "$OUT/single_pso.csv" "$REP_PSO" $j) | $(angle "$OUT/single_abc.csv" "$REP_ABC" $j) |"
        j=$((j + 1))
    done
}
{
cat <<EOF
# swarmik: Dereli & Köker (2019) reproduced

Generated by \`make demo\` ($(date -u +%Y-%m-%dT%H:%MZ), $("$SWARMIK" --version 2>/dev/null | head -n 1)); the
demo took $ELAPSED s. Every number in the "ours" columns comes from the CSV files beside this
report; rerun \`make demo\` to regenerate them. Runs: the single target was solved $SEEDS times per
solver (rows id 1..$SEEDS, run seed $RUN_SEED; each row's seed is \`swarmik_seed_derive(run seed, id)\`),
the 100 points of \`$TARGETS\` once per run seed 1..$POINT_SEEDS. Both solvers at the paper's settings:
ABC colony NP=100 (50 food sources, limit = 50·7 = 350), PSO 300 particles (constriction
χ=0.7298, c1=c2=1.49618), 500 iterations, no early stop. Errors are Euclidean distances in metres (Eq. 13).

## Verdict

$claim

## Table 2: joint angles (degrees)

The arm is redundant: every run lands on a different joint vector, so angles are not expected to
match the paper's. "Ours" is the run with the median error of each solver (ABC row id $REP_ABC,
PSO row id $REP_PSO). The paper's values are corrected per the errata below.

| angle | manual | paper PSO | paper ABC | our PSO | our ABC |
| --- | --- | --- | --- | --- | --- |
$(rows_t2)

## Table 3: ABC and PSO on the single target

Ours: median [min..max] over the $SEEDS runs.

| | population | max. iteration | iteration of the solution | position error (m) | solution time (s) | computation time (s) |
| --- | --- | --- | --- | --- | --- | --- |
| paper PSO | 300 | 500 | 311 | 3.71e-03 (printed "cm") | 0.4768 | 0.7612 |
| paper ABC | 100 | 500 | 115 | 4.75e-04 (printed "cm") | 0.2087 | 0.8884 |
| our PSO | 300 | 500 | $(mr "$pso_it") | $(mr "$pso_err") | $(mr "$pso_sol") | $(mr "$pso_comp") |
| our ABC | 100 | 500 | $(mr "$abc_it") | $(mr "$abc_err") | $(mr "$abc_sol") | $(mr "$abc_comp") |
| our PSO, inertia variant | 300 | 500 | $(mr "$psoi_it") | $(mr "$psoi_err") | $(mr "$psoi_sol") | $(mr "$psoi_comp") |
| our ABC, Eq. 10 roulette | 100 | 500 | $(mr "$abcr_it") | $(mr "$abcr_err") | $(mr "$abcr_sol") | $(mr "$abcr_comp") |

"PSO" is swarmik's default constriction PSO; "inertia variant" the classic w 0.9→0.4, c1=c2=2
(the paper does not say which PSO or which constants it used). "ABC" uses Karaboga's onlooker
rule (p = 0.9 fit/max fit + 0.1); "Eq. 10 roulette" the paper's fit/Σfit. Only the first two
rows of ours enter the verdict and the figures.

Times: the paper ran MATLAB; ours are one C process per solver on a shared 2-core machine (the
demo runs two solves at once), measured with the tool's clock, so only their ratio means much.
An error of 0 means the solver hit the target to the last bit of the build's precision (see the version above).
The single-target runs also write a per-iteration trace (Figs. 6-9), which is in their times.

## The 100-point study (Figs. 11 and 12)

$(field "$abc_perr" 5) solves per solver (100 points × $POINT_SEEDS run seeds), pooled.

| | error median (m) | error p90 (m) | worst error (m) | share under 1e-6 m | per-seed medians (m) | time median (s) | time p90 (s) |
| --- | --- | --- | --- | --- | --- | --- | --- |
| ABC | $(m "$abc_perr") | $(p90 "$abc_perr") | $(worst "$abc_perr") | $abc_pshare % | $abc_pseeds | $(m "$abc_ptime") | $(p90 "$abc_ptime") |
| PSO | $(m "$pso_perr") | $(p90 "$pso_perr") | $(worst "$pso_perr") | $pso_pshare % | $pso_pseeds | $(m "$pso_ptime") | $(p90 "$pso_ptime") |

The paper gives these two figures only as plots (no table), so there is no published number to
set beside these.

## Errata in the paper (checked here)

- Eq. 4 (Px) has lost signs; Eqs. 5-6 and the DH product of Eqs. 1-3 agree. swarmik uses the product.
- Table 2 prints decimal commas (\`48,282\` is 48.282; \`-6758\` is -6.758); θ4 of ABC is
  −4.356 (the text's value), not +4.36 (the table's).
- Table 3 labels the position error "cm", but the paper's own ABC angles (Fig. 7, full precision)
  land **$paper_abc_err m** from the manual target under Table 1 (computed now by \`swarmik fk\`):
  the published errors are most likely metres. (Table 2's PSO angles, which the paper prints to
  three decimals only, land $paper_pso_err m away; the paper reports 3.71e-03.)
- "Population 100" for ABC is read as colony size NP (50 food sources), Karaboga's convention.

## Figures

| file | paper | what |
| --- | --- | --- |
| fig06_convergence.png | Fig. 6 | ABC best error per iteration, every run and the median (log y) |
| fig07_angles.png | Fig. 7 | the 7 joint angles per iteration, ABC's median run |
| fig08_error.png | Fig. 8 | ABC vs PSO best error per iteration, median and min-max band (log y) |
| fig09_time.png | Fig. 9 | ABC vs PSO elapsed time per iteration (median over runs) |
| fig10_arm.png | Fig. 10 | the arm in 3-D: manual pose, ABC and PSO solutions |
| fig11_points_error.png | Fig. 11 | error at each of the 100 points, median and min-max over seeds (log y) |
| fig12_points_time.png | Fig. 12 | computation time at each of the 100 points |
| fig13_path_angles.png | — | joint angles along the 0.1 m circle, cold and with \`--follow\` |
| fig14_path_time.png | — | solve time per point along the circle, cold and with \`--follow\` |

Data: \`single_abc.csv\`, \`single_pso.csv\` (one row per run), \`trace_abc.csv\`, \`trace_pso.csv\`
(per iteration), \`conv_abc.csv\`, \`conv_pso.csv\` (per-iteration statistics), \`points_abc.csv\`,
\`points_pso.csv\` (100-point rows with their seed), \`points_stats_abc.csv\`, \`points_stats_pso.csv\`
(per-point statistics), \`arm.csv\` (joint origins), \`manual.csv\` (the target).
EOF
    path_section
} > "$OUT/REPORT.md"
