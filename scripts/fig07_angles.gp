# Fig. 7: the 7 joint angles of ABC's best solution per iteration (the median run).
# reads: trace_abc.csv id iteration q1 q2 q3 q4 q5 q6 q7
# q1..q7 are in degrees; rep is the run's id (scripts/plots.sh).
load 'scripts/common.gp'
if (!exists("rep")) rep = 1
set output dir.'/fig07_angles.png'
set title sprintf("Fig. 7: joint angles of ABC's best solution during the iterations (run id %d)", rep)
set xlabel "iteration (cycle)"
set ylabel "joint angle (degrees)"
set xrange [0:500]
set key outside right top
plot for [j=1:7] dir.'/trace_abc.csv' \
        using (column("id") == rep ? column("iteration") : NaN):(column(sprintf("q%d", j))) \
        with lines lw 2 title sprintf("θ_%d", j)
