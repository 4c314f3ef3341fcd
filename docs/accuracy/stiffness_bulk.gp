# Made by tinydem study; run `gnuplot stiffness_bulk.gp` in this directory to draw stiffness_bulk.png again.
set terminal pngcairo size 1000,680 enhanced font 'Sans,11'
if (!exists("out")) out = 'stiffness_bulk.png'
set output out
set datafile separator ','
set grid
set key below box
set title 'Softening the beads: the packing fraction of the settled bed'
set logscale x
set format x '10^{%L}'
set xlabel 'Young modulus E (Pa)'
set ylabel 'packing fraction of the central sub-volume'
set arrow from 10000000, graph 0 to 10000000, graph 1 nohead dashtype 2 linewidth 2 linecolor rgb 'gray40' front
set label 'default E of the scenes' at 10000000, graph 0.97 left offset 0.5, 0 textcolor rgb 'gray30' front
plot 'stiffness.csv' using "young":"packing_fraction" with linespoints pointtype 7 title 'packing fraction (0.4 s of settling)'
