set terminal pngcairo size 900,600 font 'Sans,10'
set output 'fig_field_error.png'
set logscale x
set grid
set key top left
set format x '10^{%L}'
set xlabel 'dt (s)'
set ylabel 'q = field difference^2 / seed noise^2'
set title 'Averaged displacement field against the reference, in seed noise'
set arrow from graph 0, first 2 to graph 1, first 2 nohead dt 3 lc rgb 'gray40'
set arrow from graph 0, first 1 to graph 1, first 1 nohead dt 2 lc rgb 'gray70'
plot 'fig_field_error.dat' index 0 using 1:2 with linespoints lw 2 pt 7 lc 1 title 'Gear-6', '' index 1 using 1:2 with linespoints lw 2 pt 5 lc 2 title 'Verlet'
