# scripts/common.gp - settings shared by the demo's figures (loaded by each figNN_*.gp).
#
# Call a figure as  gnuplot -e "dir='results'" scripts/figNN_name.gp
# It reads CSV files from dir (with a header row: columns are found by name)
# and writes dir/figNN_name.png.  Errors of exactly 0 cannot sit on a log
# axis: they are drawn at `floor` (1e-17 m, below double precision's 1.1e-16
# relative step at 1 m) and the axis label says so.
if (!exists("dir")) dir = 'results'
set datafile separator ","
set datafile columnheaders
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
    set terminal pngcairo size 900,600 enhanced font "Sans,11"
} else {
    set terminal png size 900,600
}
set grid lc rgb "#dddddd"
set key top right box opaque
floor = 1e-17
clip(v) = (v < floor ? floor : v)
abc_color = "#1f77b4"
pso_color = "#d62728"
