# Made by tinydem study; run `gnuplot scenes_stiffness.gp` in this directory to draw scenes_stiffness.png again.
set terminal pngcairo size 1000,680 enhanced font 'Sans,11'
if (!exists("out")) out = 'scenes_stiffness.png'
set output out
set datafile separator ','
set grid
set key below box
set title 'Softening the beads in the scenes (quick forms): heap angle and hourglass discharge rate'
set logscale x
set format x '10^{%L}'
set xrange [500000:2e+08]
set xlabel 'Young modulus E (Pa), dt scaled as E^{-2/5}'
set ylabel 'change of the outcome against the default (%)'
set y2label 'CPU time of the run (s, one thread)'
set y2tics
set ytics nomirror
set logscale y2
set key outside bottom center maxrows 3
set bmargin 9
set arrow from 10000000, graph 0 to 10000000, graph 1 nohead dashtype 2 linewidth 2 linecolor rgb 'gray40' front
set label 'default E of the scenes' at 10000000, graph 0.97 left offset 0.5, 0 textcolor rgb 'gray30' front
set object 1 rect from graph 0, first -12.6347 to graph 1, first 12.3499 behind fillcolor rgb '#9400d3' fillstyle transparent solid 0.12 noborder
set object 2 rect from graph 0, first 0 to graph 1, first 3.21741 behind fillcolor rgb '#009e73' fillstyle transparent solid 0.12 noborder
plot 'scenes_stiffness.csv' using 2:(strcol(1) eq 'heap' ? $6 : 1/0) with linespoints pointtype 7 linewidth 2 linecolor rgb '#9400d3' title 'heap: change of the angle of repose (band: its range over the seeds)', \
     '' using 2:(strcol(1) eq 'heap' ? $7 : 1/0) axes x1y2 with linespoints dashtype 2 pointtype 6 linecolor rgb '#9400d3' title 'heap: CPU time (right axis)', \
     'scenes_stiffness.csv' using 2:(strcol(1) eq 'hourglass' ? $6 : 1/0) with linespoints pointtype 9 linewidth 2 linecolor rgb '#009e73' title 'hourglass: change of the discharge rate (band: its range over the seeds)', \
     '' using 2:(strcol(1) eq 'hourglass' ? $7 : 1/0) axes x1y2 with linespoints dashtype 2 pointtype 8 linecolor rgb '#009e73' title 'hourglass: CPU time (right axis)'
