# Top view of a flight run: the reference against the flown (true) path, from the TUM files a
# run directory holds, with a close-up of one corner. Usage:
#   gnuplot -e "run='runs/rectangle_flight_truth_seed1'" tools/plots/top_view.gp
# writes <run>/top_view.png.
if (!exists("run")) run = "runs/rectangle_flight_truth_seed1"
set terminal pngcairo size 1400,700 font "sans,11"
set output run."/top_view.png"
set multiplot layout 1,2 title "Top view: reference vs flown (".run.")" noenhanced

set xlabel "x_W [m]"
set ylabel "y_W [m]"
set size ratio -1
set grid
set key top left
plot run."/reference.tum" using 2:3 with lines lw 2 lc rgb "#999999" title "reference", \
     run."/truth.tum" using 2:3 with lines lw 1 lc rgb "#d62728" title "flown (truth)"

# Close-up of the corner at (+x, -y), where the path turns from +x to +y.
set title "corner at (2.4, -0.975), close-up"
set xrange [1.8:2.5]
set yrange [-1.05:-0.35]
set key bottom right
plot run."/reference.tum" using 2:3 with linespoints lw 2 pt 7 ps 0.3 lc rgb "#999999" title "reference (100 Hz samples)", \
     run."/truth.tum" using 2:3 with linespoints lw 1 pt 7 ps 0.3 lc rgb "#d62728" title "flown (100 Hz samples)"
unset multiplot
