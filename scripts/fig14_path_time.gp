# Fig. 14 (path study): solve time per point along the circle, cold
# and with --follow (each row's compute_time_s).
# reads: path_cold.csv id compute_time_s
# reads: path_follow.csv id compute_time_s
load 'scripts/common.gp'
set output dir.'/fig14_path_time.png'
set title "Fig. 14: time per point along the 0.1 m circle (hybrid solver)"
set xlabel "point along the path"
set ylabel "solve time (us, log scale)"
set logscale y
plot dir.'/path_cold.csv' using (column("id")):(1e6 * column("compute_time_s")) with points pt 7 ps 0.5 lc rgb abc_color title "cold", \
     dir.'/path_follow.csv' using (column("id")):(1e6 * column("compute_time_s")) with points pt 5 ps 0.5 lc rgb pso_color title "--follow"
