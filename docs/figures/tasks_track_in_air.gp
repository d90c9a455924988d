# docs/figures/tasks_track_in_air.png from a run of graphs/tasks/track_in_air.yaml:
#   mvdc run graphs/tasks/track_in_air.yaml --out out/track_in_air
#   gnuplot -e "trace='out/track_in_air/default/trace.csv'; out='docs/figures/tasks_track_in_air.png'" docs/figures/tasks_track_in_air.gp
# Left: the reference `target` and the tool against time, from the start. Right: the tracking error,
# the tool against the reference at the same instant (a trace row holds the reference after the
# step, i.e. the next instant's: the previous row's is this instant's), as tracking_error_max.
set terminal pngcairo size 1200,480 font ",11"
set output out
set datafile separator ","
set key autotitle columnhead
set multiplot layout 1,2
set title "displacement from the start"
set xlabel "t [s]"
set ylabel "m"
set grid
plot trace using 1:(column("target.x") - 0.5) with lines lw 4 lc rgb "#bbbbbb" title "target.x - 0.5", \
     trace using 1:(column("ee.x") - 0.5) with lines lw 1.5 lc rgb "#1f77b4" title "ee.x - 0.5", \
     trace using 1:(column("target.z") + 0.45) with lines lw 4 lc rgb "#dddddd" title "target.z + 0.45", \
     trace using 1:(column("ee.z") + 0.45) with lines lw 1.5 lc rgb "#2ca02c" title "ee.z + 0.45"
set title "tracking error |x_{tool}(t) - x_{target}(t)|"
set xlabel "t [s]"
set ylabel "error [mm]"
px = 0.5; pz = -0.45
plot trace using 1:(e = sqrt((column("ee.x") - px)**2 + (column("ee.z") - pz)**2), \
                    px = column("target.x"), pz = column("target.z"), 1000 * e) \
     with lines lw 1.5 lc rgb "#d62728" title "tool - target"
unset multiplot
