# docs/figures/tasks_wiping.png from a run of graphs/tasks/wiping.yaml:
#   mvdc run graphs/tasks/wiping.yaml --out out/wiping
#   gnuplot -e "dir='out/wiping'; out='docs/figures/tasks_wiping.png'" docs/figures/tasks_wiping.gp
# Left: the true contact force f_ext.z of the three controllers; the reference moves over
# t = 1.5 .. 5.5 s (dashed lines). Right: the tool's tangential path error, ee.x minus the
# reference's x at the same instant (a trace row holds the reference after the step, i.e. the next
# instant's: the previous row's is this instant's), as path_error_rms.
set terminal pngcairo size 1200,480 font ",11"
set output out
set datafile separator ","
set key autotitle columnhead
set multiplot layout 1,2
set grid
set arrow 1 from 1.5, graph 0 to 1.5, graph 1 nohead dt 2 lc rgb "#888888"
set arrow 2 from 5.5, graph 0 to 5.5, graph 1 nohead dt 2 lc rgb "#888888"
set title "contact force, 10 N desired"
set xlabel "t [s]"
set ylabel "f_{ext,z} [N]"
set yrange [0:16]
plot dir."/impedance/trace.csv" using 1:"f_ext.z" with lines lw 1.5 lc rgb "#2ca02c" title "impedance (reference 2 mm in)", \
     dir."/series_admittance_impedance/trace.csv" using 1:"f_ext.z" with lines lw 1.5 lc rgb "#ff7f0e" title "series admittance-impedance", \
     dir."/mvdfc/trace.csv" using 1:"f_ext.z" with lines lw 1.5 lc rgb "#1f77b4" title "MVDFC"
set title "tangential path error x_{tool}(t) - x_{ref}(t)"
set ylabel "mm"
set autoscale y
px = 0.4
err(f) = 0
plot dir."/impedance/trace.csv" using 1:(e = column("ee.x") - px, px = column("target.x"), 1000 * e) \
         with lines lw 3 lc rgb "#2ca02c" title "impedance", \
     px = 0.4, \
     dir."/series_admittance_impedance/trace.csv" using 1:(e = column("ee.x") - px, px = column("target.x"), 1000 * e) \
         with lines lw 2 lc rgb "#ff7f0e" title "series", \
     px = 0.4, \
     dir."/mvdfc/trace.csv" using 1:(e = column("ee.x") - px, px = column("target.x"), 1000 * e) \
         with lines lw 1 lc rgb "#1f77b4" title "MVDFC"
unset multiplot
