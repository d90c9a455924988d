# docs/figures/tasks_panda_wiping.png from a run of graphs/tasks/panda_wiping.yaml:
#   mvdc run graphs/tasks/panda_wiping.yaml --out out/panda_wiping
#   gnuplot -e "trace='out/panda_wiping/z_only/trace.csv'; out='docs/figures/tasks_panda_wiping.png'" docs/figures/tasks_panda_wiping.gp
# Left: the true contact force along z (pressing: f_ext.z) and the friction's size in the x-y plane
# against time; the circle runs from t = 2 to 5 s. Right: the path in the x-y plane, mm from the
# circle's centre (0.281891, 0): the true circle (r = 25 mm), the reference (the 60-gon) and the
# tool, over the lap (t = 2..5 s). Third: the distance from the circle's centre minus r, mm, of the
# reference and the tool against time (the polygon's chords dip up to 34.3 um inside).
set terminal pngcairo size 1650,520 font ",11" noenhanced
set output out
set datafile separator ","
set key autotitle columnhead
set multiplot layout 1,3
set title "force"
set xlabel "t [s]"
set ylabel "N"
set grid
set key bottom right
plot trace using 1:(column("f_ext.z")) with lines lw 1.5 lc rgb "#1f77b4" title "f_ext.z (press)", \
     trace using 1:(sqrt(column("f_friction.x")**2 + column("f_friction.y")**2)) with lines lw 1.5 lc rgb "#d62728" \
     title "|f_friction| (x-y)", \
     10 with lines dt 2 lc rgb "#555555" title "F_d = 10 N"
set title "path in the x-y plane, t = 2..5 s"
set xlabel "x - 0.281891 [mm]"
set ylabel "y [mm]"
set size ratio -1
set key top left
set parametric
set trange [0:2*pi]
cx = 0.281891
inlap(t, v) = (t > 2.0 && t <= 5.0) ? v : 1/0
plot 25 * cos(t), 25 * sin(t) with lines lw 6 lc rgb "#dddddd" title "circle r = 25 mm", \
     trace using (inlap(column("t"), 1000 * (column("target.x") - cx))):(1000 * column("target.y")) \
     with lines lw 1.5 dt 2 lc rgb "#555555" title "reference (60-gon)", \
     trace using (inlap(column("t"), 1000 * (column("ee.x") - cx))):(1000 * column("ee.y")) \
     with lines lw 1.5 lc rgb "#1f77b4" title "tool"
unset parametric
set size noratio
set title "radial deviation from the circle"
set xlabel "t [s]"
set ylabel "|p - c| - r [mm]"
set key top right
set xrange [1.9:5.1]
radial(x, y) = 1000 * (sqrt((x - cx)**2 + y**2) - 0.025)
plot trace using 1:(radial(column("target.x"), column("target.y"))) with lines lw 1.5 dt 2 lc rgb "#555555" \
     title "reference", \
     trace using 1:(radial(column("ee.x"), column("ee.y"))) with lines lw 1.5 lc rgb "#1f77b4" title "tool"
unset multiplot
