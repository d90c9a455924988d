# docs/figures/tasks_curved.png from a run of graphs/tasks/curved.yaml (both cases):
#   mvdc run graphs/tasks/curved.yaml --out out/curved
#   gnuplot -e "arc='out/curved/arc_reference/trace.csv'; straight='out/curved/straight_reference/trace.csv'; out='docs/figures/tasks_curved.png'" docs/figures/tasks_curved.gp
# The cylinder: axis along y through (0.5, -0.8), R = 0.3 m; the path runs x = 0.4 -> 0.6 from
# t = 1.5 to 5.5 s. Left: the world-z contact force f_ext.z of both cases, and for the arc case the
# normal force F_n = f_ext . n and the friction |f_friction| (n from the tool position of the same
# row; the step's force comes from the previous row's, 0.05 mm earlier: < 0.01 N on the plot).
# Middle: the path in the x-z plane, mm: the surface, the two references and the arc case's tool.
# Right: how deep the tool is in the cylinder along its normal, R - |p - c|, mm, against x.
set terminal pngcairo size 1650,520 font ",11" noenhanced
set output out
set datafile separator ","
set key autotitle columnhead
set multiplot layout 1,3
cx = 0.5; cz = -0.8; R = 0.3
rho(x, z) = sqrt((x - cx)**2 + (z - cz)**2)
fn(x, z, fx, fz) = (fx * (x - cx) + fz * (z - cz)) / rho(x, z)
set title "force (world z), normal force, friction"
set xlabel "t [s]"
set ylabel "N"
set grid
set key center right
set xrange [1:6]
set yrange [0:13]
plot straight using 1:(column("f_ext.z")) with lines lw 1.5 lc rgb "#bbbbbb" title "f_ext.z, straight_reference", \
     arc using 1:(column("f_ext.z")) with lines lw 1.5 lc rgb "#1f77b4" title "f_ext.z, arc_reference", \
     arc using 1:(fn(column("ee.x"), column("ee.z"), column("f_ext.x"), column("f_ext.z"))) \
     with lines lw 1.5 lc rgb "#2ca02c" title "F_n (arc)", \
     arc using 1:(sqrt(column("f_friction.x")**2 + column("f_friction.z")**2)) with lines lw 1.5 lc rgb "#d62728" \
     title "|f_friction| (arc)", \
     10 with lines dt 2 lc rgb "#555555" title "F_d = 10 N"
set title "path in the x-z plane"
set xlabel "x [m]"
set ylabel "z [mm]"
set key bottom center
set xrange [0.39:0.61]
set autoscale y
set samples 400
surface(x) = 1000 * (cz + sqrt(R**2 - (x - cx)**2))
plot surface(x) with lines lw 6 lc rgb "#dddddd" title "cylinder, R = 0.3 m", \
     arc using (column("target.x")):(1000 * column("target.z")) with lines lw 1.5 dt 2 lc rgb "#555555" \
     title "arc reference (5 mm below)", \
     straight using (column("target.x")):(1000 * column("target.z")) with lines lw 1.5 dt 3 lc rgb "#999999" \
     title "straight reference", \
     arc using (column("ee.x")):(1000 * column("ee.z")) with lines lw 1.5 lc rgb "#1f77b4" title "tool (arc)"
set title "depth in the cylinder along the normal"
set xlabel "x [m]"
set ylabel "R - |p - c| [mm]"
set key top center
set yrange [0:0.35]
plot arc using (column("t") >= 1.5 ? column("ee.x") : 1/0):(1000 * (R - rho(column("ee.x"), column("ee.z")))) \
     with lines lw 1.5 lc rgb "#1f77b4" title "arc_reference", \
     straight using (column("t") >= 1.5 ? column("ee.x") : 1/0):(1000 * (R - rho(column("ee.x"), column("ee.z")))) \
     with lines lw 1.5 lc rgb "#bbbbbb" title "straight_reference"
unset multiplot
