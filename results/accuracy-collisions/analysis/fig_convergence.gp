set terminal pngcairo size 900,650 font 'Sans,10'
set output 'fig_convergence.png'
set logscale xy
set autoscale xfix
set grid
set key top left
set format y '10^{%L}'
set format x '10^{%L}'
set xlabel 'dt (s)'
set ylabel 'worst-case error'
set title 'Head-on collisions vs the exact ODE (all gamma_n, radius pairs, pair/wall)'
set arrow from graph 0, first 1e-3 to graph 1, first 1e-3 nohead dt 3 lc rgb 'gray40'
set label 'eps bound 1e-3' at graph 0.02, first 1.4e-3 tc rgb 'gray40'
plot 'fig_convergence.dat' index 0 using 1:2 with linespoints lw 2 pt 7 lc 1 title 'Gear-6 |eps error|', '' index 1 using 1:2 with linespoints lw 2 pt 5 lc 2 title 'Verlet |eps error|', '' index 0 using 1:3 with linespoints dt 2 pt 6 lc 1 title 'Gear-6 |t_c error| (rel.)', '' index 1 using 1:3 with linespoints dt 2 pt 4 lc 2 title 'Verlet |t_c error| (rel.)', 1e4*x**1.5 with lines dt 4 lc rgb 'gray60' title 'dt^{1.5}'
