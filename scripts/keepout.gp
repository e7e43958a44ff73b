# scripts/keepout.gp - an arm's spheres among obstacles, from the side and from above.
#
#   gnuplot -e "dir='results/keepout'; out='keepout.png'; target='0.5,0.3,0.7'; title='...'" scripts/keepout.gp
#
# Reads what scripts/keepout_demo.sh writes into dir: arm.dat (x y z r of each arm sphere
# in the base frame), chain.dat (the frame origins, base to end effector), and the
# obstacles' outlines per view: xz_c and xy_c (circles: centre and radius), xz and xy
# (line segments, blank-line separated).  A sphere seen along an axis is a circle of its
# own radius, so both views are exact projections.
if (!exists("dir")) dir = 'results/keepout'
if (!exists("out")) out = 'keepout.png'
if (!exists("title")) title = 'keep-out'
if (!exists("target")) target = '0,0,0'
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
    set terminal pngcairo size 1300,600 enhanced font "Sans,10"
} else {
    set terminal png size 1300,600
}
set output out
set datafile separator whitespace
# the target's coordinates from "x,y,z"
c1 = strstrt(target, ",")
rest = target[c1 + 1:]
c2 = strstrt(rest, ",")
tx = real(target[1:c1 - 1])
ty = real(rest[1:c2 - 1])
tz = real(rest[c2 + 1:])
set style fill transparent solid 0.35 noborder
set multiplot layout 1,2 title title font ",12"
set size ratio -1
set grid
set key top left
set xlabel "x (m)"
set ylabel "z (m)"
set title "from the side (xz)"
plot dir.'/xz_c' using 1:2:3 with circles lc rgb "#b2182b" fs transparent solid 0.25 title "obstacles", \
     dir.'/xz' using 1:2 with lines lw 2 lc rgb "#b2182b" notitle, \
     dir.'/arm.dat' using 1:3:4 with circles lc rgb "#2166ac" title "arm spheres", \
     dir.'/chain.dat' using 1:3 with linespoints lw 2 pt 7 ps 0.6 lc rgb "#053061" title "frames", \
     '+' using (tx):(tz) every ::0::0 with points pt 3 ps 2.5 lw 2 lc rgb "#1a9850" title "target"
set ylabel "y (m)"
set title "from above (xy)"
plot dir.'/xy_c' using 1:2:3 with circles lc rgb "#b2182b" fs transparent solid 0.25 notitle, \
     dir.'/xy' using 1:2 with lines lw 2 lc rgb "#b2182b" notitle, \
     dir.'/arm.dat' using 1:2:4 with circles lc rgb "#2166ac" notitle, \
     dir.'/chain.dat' using 1:2 with linespoints lw 2 pt 7 ps 0.6 lc rgb "#053061" notitle, \
     '+' using (tx):(ty) every ::0::0 with points pt 3 ps 2.5 lw 2 lc rgb "#1a9850" notitle
unset multiplot
