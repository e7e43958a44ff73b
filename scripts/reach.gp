# scripts/reach.gp - a reachability map (swarmik reach) in three views.
#
#   gnuplot -e "map='map.csv'; out='reach.png'; title='KUKA iiwa 14'" scripts/reach.gp
#
# Reads the map's CSV (x,y,z,reached,tried,index; the grid holds the planes through
# the base) and draws, side by side: the index as a heat map in the xz plane (y = 0)
# and in the xy plane (z = 0), and a 3-D cloud of the voxels with index > 0,
# coloured by index.  Voxels not solved (beyond the reach bound) are left blank.
if (!exists("map")) map = 'map.csv'
if (!exists("out")) out = 'reach.png'
if (!exists("title")) title = 'reachability map'
set datafile separator ","
set datafile columnheaders
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
    set terminal pngcairo size 1500,520 enhanced font "Sans,10"
} else {
    set terminal png size 1500,520
}
set output out
set palette defined (0 "#f7fbff", 0.25 "#9ecae1", 0.5 "#4292c6", 0.75 "#08519c", 1 "#08306b")
set cbrange [0:1]
set cblabel "reachability index (reached / tried)"
# The grid's step: the smallest gap between two x values of the map.
stats map using 1 nooutput
step = 1e9
prev = STATS_min
stats map using (d = $1 - prev, (d > 1e-12 && d < step ? step = d : 0), prev = $1) nooutput
if (step > 1e8) step = 0.1
near0(v) = (abs(v) < step / 2)
blank(v, keep) = (keep ? v : NaN)
set multiplot layout 1,3 title title.": reachability index" font ",12"
set size ratio -1
set xlabel "x (m)"
set ylabel "z (m)"
set title "xz plane through the base (y = 0)"
plot map using 1:(blank($3, near0($2) && $5 > 0)):(step / 2):(step / 2):6 with boxxyerror fs solid noborder palette notitle
set ylabel "y (m)"
set title "xy plane through the base (z = 0)"
plot map using 1:(blank($2, near0($3) && $5 > 0)):(step / 2):(step / 2):6 with boxxyerror fs solid noborder palette notitle
set size noratio
set title "voxels with index > 0"
set xlabel "x (m)"
set ylabel "y (m)"
set zlabel "z (m)" rotate
set view 62, 32
set view equal xyz
unset colorbox
splot map using 1:2:(blank($3, $6 > 0)):6 with points pt 7 ps 0.5 palette notitle
unset multiplot
