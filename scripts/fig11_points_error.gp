# Fig. 11: position error at each of the 100 workspace points, median and
# min-max over the run seeds.
# reads: points_stats_abc.csv id err_median_m err_min_m err_max_m
# reads: points_stats_pso.csv id err_median_m err_min_m err_max_m
load 'scripts/common.gp'
set output dir.'/fig11_points_error.png'
set title "Fig. 11: position error calculated for 100 different points (median, min-max over seeds)"
set xlabel "point"
set ylabel "position error (m, log scale; 0 drawn at 1e-17)"
set logscale y
set format y "10^{%T}"
set xrange [0:101]
set key center right box opaque
plot dir.'/points_stats_abc.csv' \
        using (column("id") - 0.2):(clip(column("err_median_m"))):(clip(column("err_min_m"))):(clip(column("err_max_m"))) \
        with yerrorbars pt 7 ps 0.6 lc rgb abc_color title "ABC (NP=100)", \
     dir.'/points_stats_pso.csv' \
        using (column("id") + 0.2):(clip(column("err_median_m"))):(clip(column("err_min_m"))):(clip(column("err_max_m"))) \
        with yerrorbars pt 5 ps 0.6 lc rgb pso_color title "PSO (300 particles)"
