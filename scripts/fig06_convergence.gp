# Fig. 6: ABC's best position error per iteration on the paper's target.
# reads: trace_abc.csv id iteration best_error_m
# reads: conv_abc.csv iteration median_m
# runs: how many runs (row ids 1..runs) the trace holds; set by scripts/plots.sh.
load 'scripts/common.gp'
if (!exists("runs")) runs = 10
set output dir.'/fig06_convergence.png'
set title sprintf("Fig. 6: ABC position error of the end effector (NP=100, %d runs)", runs)
set xlabel "iteration (cycle)"
set ylabel "best position error (m, log scale; 0 drawn at 1e-17)"
set logscale y
set format y "10^{%T}"
set xrange [0:500]
plot for [k=1:runs] dir.'/trace_abc.csv' \
        using (column("id") == k ? column("iteration") : NaN):(clip(column("best_error_m"))) \
        with lines lw 1 lc rgb "#9ecae1" title (k == 1 ? "each run" : ""), \
     dir.'/conv_abc.csv' using "iteration":(clip(column("median_m"))) \
        with lines lw 3 lc rgb abc_color title "median over runs"
