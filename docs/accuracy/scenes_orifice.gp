# Made by tinydem study; run `gnuplot scenes_orifice.gp` in this directory to draw scenes_orifice.png again.
set terminal pngcairo size 1000,680 enhanced font 'Sans,11'
if (!exists("out")) out = 'scenes_orifice.png'
set output out
set datafile separator ','
set grid
set key below box
set title 'Funnel (quick form, 800 beads of d = 2.25 mm): discharge rate against the orifice diameter'
set xlabel 'orifice diameter D (mm)'
set ylabel 'discharge rate W (g/s)'
set key inside top left box
set xrange [0:*]
set yrange [0:*]
set samples 400
W(D) = D > 0.0033750000000000004 ? 2911.6811589406975 * (D - 0.0033750000000000004)**2.5 : 1/0
set arrow from 13, graph 0 to 13, graph 1 nohead dashtype 2 linewidth 2 linecolor rgb 'gray40' front
set label 'default orifice of funnel.toml' at 13, graph 0.97 left offset 0.5, 0 textcolor rgb 'gray30' front
plot 'scenes_orifice.csv' using (1000*$1):(1000*$3) with points pointtype 7 pointsize 1.5 title 'measured (rate over 20-80% of the discharge)', \
     [0:1000*0.02185] 1000*W(x/1000) with lines linewidth 2 title 'Beverloo, k = 1.5, fitted C = 0.62 (rho_b = 0.6 rho)'
