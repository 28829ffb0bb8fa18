set terminal pngcairo size 900,650 font 'Sans,10'
set output 'fig_pareto.png'
set logscale xy
set grid
set key top right
set format x '10^{%L}'
set xlabel 'worst restitution error |eps - eps_{exact}| (collision study)'
set ylabel 'wall time per drive cycle (s), paper scene'
set title 'Run time against error; labels: dt (s); line: front of the admissible points'
set arrow from first 0.001, graph 0 to first 0.001, graph 1 nohead dt 3 lc rgb 'gray40'
plot 'fig_pareto.dat' index 2 using 1:2 with lines lw 2 lc rgb 'gray50' title 'front', '' index 0 using 1:2 with points pt 7 ps 1.3 lc 1 title 'Gear-6', '' index 1 using 1:2 with points pt 5 ps 1.3 lc 2 title 'Verlet', '' index 0 using 1:2:(sprintf('%.2g', $3)) with labels offset 1.5,0.8 font ',8' notitle, '' index 1 using 1:2:(sprintf('%.2g', $3)) with labels offset 1.5,-0.8 font ',8' notitle, '' index 3 using 1:2 with points pt 6 ps 3 lw 2 lc rgb 'black' title 'default', '' index 4 using 1:2 with points pt 2 ps 2.5 lw 2 lc rgb 'red' title 'fails field, ledger or stability'
