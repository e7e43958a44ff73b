# Fig. 13 (path study): joint angles along the 0.1 m circle, solved
# cold (each row from a random swarm: the arm jumps) and with --follow (each
# row from the previous answer: smooth curves).
# reads: path_cold.csv id q1 q2 q3 q4 q5 q6 q7
# reads: path_follow.csv id q1 q2 q3 q4 q5 q6 q7
load 'scripts/common.gp'
set terminal push
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
    set terminal pngcairo size 900,900 enhanced font "Sans,11"
}
set output dir.'/fig13_path_angles.png'
set multiplot layout 2,1 title "Fig. 13: joint angles along a 0.1 m circle (200 points, hybrid solver)"
set xlabel "point along the path"
set ylabel "angle (deg)"
set key outside right
set title "cold: every point solved from a random swarm"
plot for [j=1:7] dir.'/path_cold.csv' using (column("id")):(column("q".j)) with linespoints pt 7 ps 0.3 title "q".j
set title "--follow: every point started at the previous answer"
plot for [j=1:7] dir.'/path_follow.csv' using (column("id")):(column("q".j)) with lines lw 2 title "q".j
unset multiplot
