#!/bin/sh
# scripts/plots.sh - draw the paper's Figs. 6-12 as PNG from the CSV files
# scripts/demo.sh left in RESULTS (default results/), with gnuplot.
# Run from the top of the tree (make plots does).  Exit 3 when gnuplot is missing.
set -eu
OUT=${RESULTS:-results}
if ! command -v gnuplot >/dev/null 2>&1; then
    echo "plots: gnuplot is not installed: plots skipped." >&2
    echo "plots: to draw them: sudo apt-get install -y gnuplot-nox (or sh mk/deps.sh plots), then make plots" >&2
    exit 3
fi
for f in single_abc.csv trace_abc.csv conv_abc.csv conv_pso.csv arm.csv manual.csv \
         points_stats_abc.csv points_stats_pso.csv representative.csv; do
    [ -r "$OUT/$f" ] || { echo "plots: $OUT/$f is missing: run make demo first" >&2; exit 1; }
done
runs=$(awk 'END { print NR - 1 }' "$OUT/single_abc.csv")
rep=$(awk -F, '$1 == "abc" { print $2 }' "$OUT/representative.csv")
n=0
for g in scripts/fig*.gp; do
    # gnuplot's warnings (a column it cannot read, an empty plot) fail the plot.
    msg=$(gnuplot -e "dir='$OUT'; runs=$runs; rep=$rep" "$g" 2>&1) || { echo "$msg" >&2; exit 1; }
    if [ -n "$msg" ]; then echo "plots: $g: $msg" >&2; exit 1; fi
    n=$((n + 1))
done
echo "plots: wrote $n figures: $(cd "$OUT" && ls fig*.png | tr '\n' ' ')in $OUT/"
