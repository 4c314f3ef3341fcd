# Made by tinydem study; run `gnuplot dials.gp` in this directory to draw dials.png again.
set terminal pngcairo size 1000,680 enhanced font 'Sans,11'
if (!exists("out")) out = 'dials.png'
set output out
set datafile separator ','
set grid
set key below box
set title 'Sort interval and force block size: cost of 0.15 s of a settling bed (one thread)'
set logscale x
set xlabel 'sort interval (steps) or block size (particles)'
set ylabel 'CPU time of the run (s, one thread = wall time when idle)'
set yrange [0:*]
set arrow from 1000, graph 0 to 1000, graph 1 nohead dashtype 2 linewidth 2 linecolor rgb 'gray40' front
set label 'default sort interval' at 1000, graph 0.97 left offset 0.5, 0 textcolor rgb 'gray30' front
set arrow from 512, graph 0 to 512, graph 1 nohead dashtype 2 linewidth 2 linecolor rgb 'gray40' front
set label 'default block size' at 512, graph 0.9 left offset 0.5, 0 textcolor rgb 'gray30' front
plot 'dials.csv' using (strcol("dial") eq 'sort_interval' ? column("value") : NaN):"cpu_s" with linespoints pointtype 4 title 'sort interval', \
     'dials.csv' using (strcol("dial") eq 'block_size' ? column("value") : NaN):"cpu_s" with linespoints pointtype 8 title 'block size', \
     0.319098 with lines dashtype 3 linecolor rgb 'gray40' title 'defaults (sort 1000, block 512), 1 thread'
