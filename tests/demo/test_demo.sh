#!/bin/sh
# tests/demo/test_demo.sh - the demo's inputs and outputs, on a small run.
#
#   SWARMIK=build/swarmik REAL=double WORK=build/demo-test sh tests/demo/test_demo.sh
#
# 1. data/targets100.csv: 100 rows with ids 1..100 whose x,y,z is the FK of
#    their own angles (checked with swarmik fk) and, in double, what
#    `swarmik sample -n 100 --seed 2019` prints (so anyone can regenerate it).
# 2. scripts/demo.sh on 2 runs of the single target and 6 of the points, then
#    tests/demo/check_columns.sh: every CSV has the columns the gnuplot scripts read.
# 3. REPORT.md's ABC median error is the median of single_abc.csv's error_m,
#    recomputed here another way (sort, then the middle rows).
# 4. With gnuplot installed, scripts/plots.sh draws 9 PNG files without a warning.
# 5. make validate's tool on a small budget: ABC gets Sphere (D=30) below 1e-4
#    in 50,000 evaluations, and 1 or 2 worker processes print the same table.
set -u
SWARMIK=${SWARMIK:-build/swarmik}
VALIDATE=${VALIDATE:-}
REAL=${REAL:-double}
WORK=${WORK:-build/demo-test}
TARGETS=data/targets100.csv
export LC_ALL=C
. tests/lib.sh
t_begin "demo-test ($REAL)" demo

rm -rf "$WORK"
mkdir -p "$WORK"

# --- 1. the committed targets ---------------------------------------------------
if [ "$(head -n 1 "$TARGETS")" = "id,x,y,z,q1,q2,q3,q4,q5,q6,q7" ] &&
   [ "$(awk -F, 'NR > 1 && $1 == NR - 1 { n++ } END { print n }' "$TARGETS")" = 100 ] &&
   [ "$(wc -l < "$TARGETS")" -eq 101 ]; then ok; else fail "$TARGETS: want header id,x,y,z,q1..q7 and ids 1..100"; fi

# swarmik fk reads the q1..q7 columns of the file itself and keeps the id.
"$SWARMIK" fk "$TARGETS" > "$WORK/fk.csv" 2> "$WORK/fk.err"
worst=$(awk -F, 'NR == FNR { if (FNR > 1) { x[$1] = $2; y[$1] = $3; z[$1] = $4 } next }
        FNR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
        { k = $c["id"]; if (!(k in x)) { print "missing"; exit }
          d = sqrt((x[k] - $c["x"])^2 + (y[k] - $c["y"])^2 + (z[k] - $c["z"])^2)
          if (d > w) w = d; n++ }
        END { if (n != 100) print "rows=" n; else printf "%.3g", w + 0 }' "$TARGETS" "$WORK/fk.csv")
if awk -v w="$worst" 'BEGIN { exit !(w ~ /^[0-9.e+-]+$/ && w + 0 < 1e-6) }'; then ok; else
    fail "$TARGETS: FK of the rows' angles vs their x,y,z: $worst (want < 1e-6 m on 100 rows)"; fi

# The angles come from the PRNG alone and must match to the digit; x,y,z is
# FK output, so allow for a last-digit change should the FK code change.
if [ "$REAL" = double ]; then
    "$SWARMIK" sample -n 100 --seed 2019 > "$WORK/sample.csv" 2> "$WORK/sample.err"
    diffs=$(awk -F, 'NR == FNR { row[FNR] = $0; next }
        { split(row[FNR], a, ","); if (FNR == 1) { if (row[1] != $0) n++; next }
          for (i = 1; i <= 11; i++) {
              d = a[i] - $i; if (d < 0) d = -d
              if ((i == 1 || i > 4) ? a[i] != $i : d > 1e-9) n++ } }
        END { print n + (FNR != 101) }' "$TARGETS" "$WORK/sample.csv")
    if [ "$diffs" = 0 ]; then ok; else
        fail "$TARGETS differs from 'swarmik sample -n 100 --seed 2019' in $diffs places (see $WORK/sample.csv)"; fi
fi

# --- 2. a small demo and the columns the plots read --------------------------------
head -n 7 "$TARGETS" > "$WORK/targets6.csv"
if SWARMIK=$SWARMIK RESULTS=$WORK/results SEEDS=2 POINT_SEEDS=2 TARGETS=$WORK/targets6.csv \
        sh scripts/demo.sh > "$WORK/demo.out" 2> "$WORK/demo.err"; then ok; else
    fail "scripts/demo.sh failed: $(cat "$WORK/demo.err")"; fi
if sh tests/demo/check_columns.sh "$WORK/results" > "$WORK/columns.out"; then ok; else
    fail "columns: $(cat "$WORK/columns.out")"; fi
for f in single_abc single_pso points_abc points_pso; do
    want=$([ "${f#points}" != "$f" ] && echo 13 || echo 3)   # rows + header
    if [ "$(wc -l < "$WORK/results/$f.csv")" -eq "$want" ]; then ok; else
        fail "$f.csv has $(wc -l < "$WORK/results/$f.csv") lines, want $want"; fi
done
if [ "$(awk 'END { print NR }' "$WORK/results/conv_abc.csv")" -eq 502 ]; then ok; else
    fail "conv_abc.csv should hold iterations 0..500 and a header"; fi

# --- 3. the report's numbers are the run's -------------------------------------------
col=$(head -n 1 "$WORK/results/single_abc.csv" | tr ',' '\n' | grep -nx error_m | cut -d: -f1)
median=$(tail -n +2 "$WORK/results/single_abc.csv" | cut -d, -f"$col" | sort -g |
         awk '{ v[NR] = $1 } END { printf "%.3g", (v[1] + v[2]) / 2 }')
if grep -q "^| our ABC | 100 | 500 | .* | $median \[" "$WORK/results/REPORT.md"; then ok; else
    fail "REPORT.md's ABC error is not the CSV's median $median: $(grep '^| our ABC' "$WORK/results/REPORT.md")"; fi
if grep -q '^## Verdict' "$WORK/results/REPORT.md" && grep -q 'Table 2 prints decimal commas' "$WORK/results/REPORT.md"
then ok; else fail "REPORT.md lacks the verdict or the errata"; fi

# --- 4. the plots, when gnuplot is here --------------------------------------------
if command -v gnuplot >/dev/null 2>&1; then
    if RESULTS=$WORK/results sh scripts/plots.sh > "$WORK/plots.out" 2>&1; then ok; else
        fail "plots: $(cat "$WORK/plots.out")"; fi
    n=0
    for p in "$WORK"/results/fig*.png; do
        [ "$(od -An -c -N4 "$p" 2>/dev/null | tr -d ' ')" = "211PNG" ] && n=$((n + 1))
    done
    if [ "$n" -eq 9 ]; then ok; else fail "want 9 PNG files, found $n"; fi
else
    echo "demo-test: plot checks skipped: gnuplot is not installed (sh mk/deps.sh plots; CI installs gnuplot-nox)"
fi

# --- 5. the validation tool ---------------------------------------------------------
if [ -n "$VALIDATE" ]; then
    "$VALIDATE" --runs 2 --evals 50000 --jobs 1 > "$WORK/val1" 2>&1
    "$VALIDATE" --runs 2 --evals 50000 --jobs 2 > "$WORK/val2" 2>&1
    if [ "$(tail -n +3 "$WORK/val1")" = "$(tail -n +3 "$WORK/val2")" ] && [ "$(grep -c '^ABC ' "$WORK/val1")" -eq 5 ]
    then ok; else fail "validate: 1 and 2 jobs disagree, or not 5 ABC rows: $(cat "$WORK/val1")"; fi
    if awk '$1 == "ABC" && $2 == "Sphere" { found = 1; bad = !($3 + 0 < 1e-4) } END { exit !(found && !bad) }' "$WORK/val1"
    then ok; else fail "validate: ABC Sphere mean not below 1e-4: $(grep Sphere "$WORK/val1")"; fi
else
    echo "demo-test: validate checks skipped: no VALIDATE binary given"
fi

# --- 6. make demo on a machine without expat or gnuplot ------------------------------
# (DEPS_ABSENT: mk/deps.sh takes them as missing and not installable) it says
# what it needs, builds swarmik without URDF support, and still writes CSV and
# report; once, in the double pass (a build of its own under $WORK/fresh).
if [ "$REAL" = double ] && command -v "${MAKE:-make}" >/dev/null 2>&1; then
    DEPS_ABSENT="urdf plots" "${MAKE:-make}" -s --no-print-directory REAL=double O="$WORK/fresh" \
        RESULTS="$WORK/fresh-results" DEMO_ENV="SEEDS=1 POINT_SEEDS=1" demo >"$WORK/fresh.out" 2>&1
    rc=$?
    if [ $rc -eq 0 ]; then ok; else fail "make demo without expat: exit $rc: $(tail -3 "$WORK/fresh.out")"; fi
    for want in "deps: urdf - " "building swarmik without URDF support" "plots skipped"; do
        if grep -qF -- "$want" "$WORK/fresh.out"; then ok; else fail "make demo without expat does not say '$want'"; fi
    done
    if [ -x "$WORK/fresh/nourdf/swarmik" ] && [ -s "$WORK/fresh-results/REPORT.md" ]; then ok; else
        fail "make demo without expat: no URDF=0 swarmik or no REPORT.md"; fi
fi

t_end
