# Made by tinydem study; run `gnuplot effects.gp` in this directory to draw effects.png again.
set terminal pngcairo size 1000,680 enhanced font 'Sans,11'
if (!exists("out")) out = 'effects.png'
set output out
set datafile separator ','
set grid
set key below box
set title 'Effects on and off: settled bed of 800 beads (first bar: the scenes'' set rotation sliding rolling, the default)'
set style fill solid 0.5 border -1
set boxwidth 0.6
set xtics rotate by -30 left
set bmargin 8
set ylabel 'CPU time of the run (s, one thread = wall time when idle)'
set y2label 'packing fraction - that of the scenes'' set'
set y2tics
set ytics nomirror
set yrange [0:*]
set xrange [-0.6:8-0.4]
plot 'effects.csv' using 0:"cpu_s":xtic(stringcolumn("label")) with boxes title 'CPU time', \
     '' using 0:"change" axes x1y2 with points pointtype 7 pointsize 1.8 linecolor rgb 'red' title 'change of the packing fraction (right axis)'
