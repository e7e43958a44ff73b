# Fig. 9: ABC and PSO computation time over the 500 iterations (median over runs).
# reads: conv_abc.csv iteration elapsed_median_s
# reads: conv_pso.csv iteration elapsed_median_s
load 'scripts/common.gp'
set output dir.'/fig09_time.png'
set title "Fig. 9: ABC and PSO computation time (elapsed since start, median over runs)"
set xlabel "iteration"
set ylabel "elapsed time (ms)"
set xrange [0:500]
set key top left box opaque
plot dir.'/conv_abc.csv' using "iteration":(1000 * column("elapsed_median_s")) \
        with lines lw 3 lc rgb abc_color title "ABC (NP=100)", \
     dir.'/conv_pso.csv' using "iteration":(1000 * column("elapsed_median_s")) \
        with lines lw 3 lc rgb pso_color title "PSO (300 particles)"
