# Fig. 12: computation time at each of the 100 workspace points, median and
# min-max over the run seeds.
# reads: points_stats_abc.csv id time_median_s time_min_s time_max_s
# reads: points_stats_pso.csv id time_median_s time_min_s time_max_s
load 'scripts/common.gp'
set output dir.'/fig12_points_time.png'
set title "Fig. 12: computation time for 100 different points (500 iterations; median, min-max over seeds)"
set xlabel "point"
set ylabel "computation time (ms)"
set xrange [0:101]
set yrange [0:*]
set key top right box opaque
set offsets 0, 0, graph 0.12, 0
plot dir.'/points_stats_abc.csv' \
        using (column("id") - 0.2):(1000 * column("time_median_s")):(1000 * column("time_min_s")):(1000 * column("time_max_s")) \
        with yerrorbars pt 7 ps 0.6 lc rgb abc_color title "ABC (NP=100)", \
     dir.'/points_stats_pso.csv' \
        using (column("id") + 0.2):(1000 * column("time_median_s")):(1000 * column("time_min_s")):(1000 * column("time_max_s")) \
        with yerrorbars pt 5 ps 0.6 lc rgb pso_color title "PSO (300 particles)"
