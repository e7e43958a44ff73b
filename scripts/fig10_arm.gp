# Fig. 10: the arm drawn in 3-D through its joint origins (base, joints 1-7,
# end effector): the manual pose 45,0,45,0,45,0,0 deg and the ABC and PSO
# solutions of the median runs, and the target (manual.csv).
# reads: arm.csv pose frame x y z
# reads: manual.csv x y z
load 'scripts/common.gp'
set output dir.'/fig10_arm.png'
set title "Fig. 10: the arm in the manual pose and in the ABC and PSO solutions"
set xlabel "x (m)" offset 0,-1
set ylabel "y (m)" offset 1,0
set zlabel "z (m)" rotate parallel
set view 68, 38, 1.0, 1.1
set grid x y z vertical lc rgb "#cccccc"
set border 4095 lc rgb "#888888"
set xyplane at 0
set xtics 0.25
set ytics 0.25
set ztics 0.25
set key top left box opaque
pose(p) = (strcol("pose") eq p)
splot dir.'/arm.csv' using (pose("manual") ? column("x") : NaN):"y":"z" \
        with linespoints lw 5 pt 7 ps 1.3 lc rgb "#555555" title "manual pose", \
      '' using (pose("abc") ? column("x") : NaN):"y":"z" \
        with linespoints lw 3 pt 7 ps 1 lc rgb abc_color title "ABC solution", \
      '' using (pose("pso") ? column("x") : NaN):"y":"z" \
        with linespoints lw 3 pt 7 ps 1 lc rgb pso_color title "PSO solution", \
      dir.'/manual.csv' using "x":"y":"z" with points pt 3 ps 3 lw 2 lc rgb "#2ca02c" title "target"
