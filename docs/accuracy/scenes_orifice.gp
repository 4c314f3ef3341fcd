# Made by tinydem study; run `gnuplot scenes_orifice.gp` in this directory to draw scenes_orifice.png again.
set terminal pngcairo size 1000,680 enhanced font 'Sans,11'
if (!exists("out")) out = 'scenes_orifice.png'
set output out
set datafile separator ','
set grid
set key below box
set title 'Funnel (quick form, 600 beads of d = 4.5 mm): discharge rate against the orifice diameter'
set xlabel 'orifice diameter D (mm)'
set ylabel 'discharge rate W (g/s)'
set key inside top left box
set xrange [0:*]
set yrange [0:*]
set samples 400
W(D) = D > 0.0067500000000000008 ? 2819.3415934231311 * (D - 0.0067500000000000008)**2.5 : 1/0
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 2 linewidth 2 linecolor rgb 'gray40' front
set label 'default orifice of funnel.toml' at 24, graph 0.97 left offset 0.5, 0 textcolor rgb 'gray30' front
plot 'scenes_orifice.csv' using (1000*$1):(1000*$3) with points pointtype 7 pointsize 1.5 title 'measured (rate over 20-80% of the discharge)', \
     [0:1000*0.0368] 1000*W(x/1000) with lines linewidth 2 title 'Beverloo, k = 1.5, fitted C = 0.6 (rho_b = 0.6 rho)'
