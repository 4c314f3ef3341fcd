# Made by tinydem study; run `gnuplot dt_impacts_cost.gp` in this directory to draw dt_impacts_cost.png again.
set terminal pngcairo size 1000,680 enhanced font 'Sans,11'
if (!exists("out")) out = 'dt_impacts_cost.png'
set output out
set datafile separator ','
set grid
set key below box
set title 'Impacts on a wall: error against the CPU time of one impact (dt from t_c to t_c/1000)'
set logscale xy
set format y '10^{%L}'
set xlabel 'CPU time of one impact (s, one thread; the set-up of a World dominates above t_c/50)'
set ylabel 'relative error against the exact solution of the model'
plot 'dt_impacts.csv' using "cpu_s":(strcol("case") eq 'wall normal e_n=1' ? column("err_contact_time") : NaN) with linespoints linestyle 1 title 'wall normal e_n=1: contact time (order 2.00)', \
     'dt_impacts.csv' using "cpu_s":(strcol("case") eq 'wall normal e_n=1' ? column("err_restitution") : NaN) with linespoints linestyle 3 title 'wall normal e_n=1: restitution (order 2.54)', \
     'dt_impacts.csv' using "cpu_s":(strcol("case") eq 'wall normal e_n=0.5' ? column("err_contact_time") : NaN) with linespoints linestyle 7 title 'wall normal e_n=0.5: contact time (order 1.02)', \
     'dt_impacts.csv' using "cpu_s":(strcol("case") eq 'wall normal e_n=0.5' ? column("err_restitution") : NaN) with linespoints linestyle 9 title 'wall normal e_n=0.5: restitution (order 0.94)', \
     'dt_impacts.csv' using "cpu_s":(strcol("case") eq 'wall oblique e_n=1' ? column("err_spin") : NaN) with linespoints linestyle 13 title 'wall oblique e_n=1: spin (order 2.37)', \
     'dt_impacts.csv' using "cpu_s":(strcol("case") eq 'wall oblique e_n=0.5' ? column("err_spin") : NaN) with linespoints linestyle 15 title 'wall oblique e_n=0.5: spin (order 1.14)'
