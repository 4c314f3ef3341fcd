# Made by tinydem study; run `gnuplot skin.gp` in this directory to draw skin.png again.
set terminal pngcairo size 1000,680 enhanced font 'Sans,11'
if (!exists("out")) out = 'skin.png'
set output out
set datafile separator ','
set grid
set key below box
set title 'Neighbour skin: cost of a settling bed (results bit for bit identical at every skin)'
set logscale x
set logscale y2
set xlabel 'skin / smallest radius'
set ylabel 'CPU time of the run (s, one thread = wall time when idle)'
set y2label 'list rebuilds'
set y2tics
set ytics nomirror
set yrange [0:*]
set arrow from 0.25, graph 0 to 0.25, graph 1 nohead dashtype 2 linewidth 2 linecolor rgb 'gray40' front
set label 'default skin' at 0.25, graph 0.97 left offset 0.5, 0 textcolor rgb 'gray30' front
plot 'skin.csv' using (column("skin_over_rmin") > 0 ? column("skin_over_rmin") : NaN):"cpu_s" with linespoints pointtype 7 title 'CPU time', \
     '' using (column("skin_over_rmin") > 0 ? column("skin_over_rmin") : NaN):"rebuilds" axes x1y2 with linespoints pointtype 5 title 'rebuilds (right axis)', \
     0.638037 with lines dashtype 3 linewidth 2 title 'rebuild every step'
