# Fig. 8: ABC and PSO position error per iteration: median and min-max band over runs.
# reads: conv_abc.csv iteration median_m min_m max_m
# reads: conv_pso.csv iteration median_m min_m max_m
load 'scripts/common.gp'
set output dir.'/fig08_error.png'
set title "Fig. 8: ABC (NP=100) and PSO (300 particles) position error comparison"
set xlabel "iteration"
set ylabel "best position error (m, log scale; 0 drawn at 1e-17)"
set logscale y
set format y "10^{%T}"
set xrange [0:500]
set yrange [5e-18:1]
set style fill transparent solid 0.2 noborder
plot dir.'/conv_abc.csv' using "iteration":(clip(column("min_m"))):(clip(column("max_m"))) \
        with filledcurves lc rgb abc_color title "ABC min-max over runs", \
     dir.'/conv_pso.csv' using "iteration":(clip(column("min_m"))):(clip(column("max_m"))) \
        with filledcurves lc rgb pso_color title "PSO min-max over runs", \
     dir.'/conv_abc.csv' using "iteration":(clip(column("median_m"))) \
        with lines lw 3 lc rgb abc_color title "ABC median", \
     dir.'/conv_pso.csv' using "iteration":(clip(column("median_m"))) \
        with lines lw 3 lc rgb pso_color title "PSO median"
