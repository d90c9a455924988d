# docs/figures/tasks_step_down.png from a run of graphs/tasks/step_down.yaml:
#   mvdc run graphs/tasks/step_down.yaml --out out/step_down
#   gnuplot -e "dir='out/step_down'; out='docs/figures/tasks_step_down.png'" docs/figures/tasks_step_down.gp
# Left: the true contact force f_ext.z of each case around the edge (the tool reaches x = 0.5 m at
# t = 3.5 s, dashed). Right: the tool's path in the x-z plane over the same time, 1000 (z + 0.5) mm
# against x, with the two top faces (grey): z = -0.500 for x < 0.5, z = -0.505 beyond (the tool
# point presses 0.2 mm into a face at 10 N).
set terminal pngcairo size 1200,480 font ",11"
set output out
set datafile separator ","
set key autotitle columnhead
set multiplot layout 1,2
set grid
set title "contact force around the edge"
set xlabel "t [s]"
set ylabel "f_{ext,z} [N]"
set xrange [3.3:4.6]
set yrange [0:17]
set arrow 1 from 3.5, graph 0 to 3.5, graph 1 nohead dt 2 lc rgb "#888888"
plot dir."/zeta2_1/trace.csv" using 1:"f_ext.z" with lines lw 1.5 lc rgb "#d62728" title "MVDFC zeta2 = 1 < zeta1 = 4", \
     dir."/zeta2_4/trace.csv" using 1:"f_ext.z" with lines lw 1.5 lc rgb "#1f77b4" title "MVDFC zeta2 = zeta1 = 4", \
     dir."/series_admittance_impedance/trace.csv" using 1:"f_ext.z" with lines lw 1.5 lc rgb "#ff7f0e" title "series admittance-impedance", \
     dir."/impedance/trace.csv" using 1:"f_ext.z" with lines lw 1.5 lc rgb "#2ca02c" title "impedance"
unset arrow 1
set title "tool path over the edge (t = 3.3 .. 4.6 s)"
set xlabel "x [m]"
set ylabel "z + 0.5 [mm]"
set xrange [0.49:0.555]
set yrange [-6:3]
set object 1 rect from 0.3, -10 to 0.5, 0 fc rgb "#dddddd" fs solid 0.6 noborder behind
set object 2 rect from 0.5, -10 to 0.7, -5 fc rgb "#dddddd" fs solid 0.6 noborder behind
inwin(t) = (t >= 3.3 && t <= 4.6)
plot dir."/zeta2_1/trace.csv" using (inwin($1) ? column("ee.x") : NaN):(1000 * (column("ee.z") + 0.5)) \
         with lines lw 1.5 lc rgb "#d62728" title "MVDFC zeta2 = 1", \
     dir."/zeta2_4/trace.csv" using (inwin($1) ? column("ee.x") : NaN):(1000 * (column("ee.z") + 0.5)) \
         with lines lw 1.5 lc rgb "#1f77b4" title "MVDFC zeta2 = 4", \
     dir."/series_admittance_impedance/trace.csv" using (inwin($1) ? column("ee.x") : NaN):(1000 * (column("ee.z") + 0.5)) \
         with lines lw 1.5 lc rgb "#ff7f0e" title "series", \
     dir."/impedance/trace.csv" using (inwin($1) ? column("ee.x") : NaN):(1000 * (column("ee.z") + 0.5)) \
         with lines lw 1.5 lc rgb "#2ca02c" title "impedance"
unset multiplot
