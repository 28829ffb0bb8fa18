set terminal pngcairo size 900,640 font 'sans,11' noenhanced
set output 'phase_map.png'
set logscale x
set logscale y
set xrange [35.7143:14000]
set yrange [3.57143:28]
set ytics ('5' 5, '7.071' 7.07107, '10' 10, '14.14' 14.1421, '20' 20)
set xlabel 'material.gamma_n'
set ylabel 'drive.frequency'
set rmargin 28
set label 1 sprintf('h/L %.2f, v* %.2f', 1.24057, 1.85313) at graph 1.02, first 5 left
set label 2 sprintf('h/L %.2f, v* %.2f', 0.82163, 1.31036) at graph 1.02, first 7.07107 left
set label 3 sprintf('h/L %.2f, v* %.2f', 0.801455, 0.926563) at graph 1.02, first 10 left
set label 4 sprintf('h/L %.2f, v* %.2f', 0.767513, 0.655179) at graph 1.02, first 14.1421 left
set label 5 sprintf('h/L %.2f, v* %.2f', 0.74041, 0.463281) at graph 1.02, first 20 left
set title 'wall flow at the column x = 0.1 L (95 % t-test over seeds)'
set key below horizontal
plot 'phase_map.dat' using 1:($3==0?$2:1/0) with points pt 7 ps 2.2 lc rgb '#2166ac' title 'down (bulk rolls)', \
     'phase_map.dat' using 1:($3==1?$2:1/0) with points pt 7 ps 2.2 lc rgb '#b2182b' title 'up (surface-type rolls)', \
     'phase_map.dat' using 1:($3==2?$2:1/0) with points pt 6 ps 2.2 lc rgb '#777777' title 'undetermined', \
     'phase_boundaries.dat' using 1:2:3:4 with xerrorbars pt 2 ps 1.5 lc rgb 'black' title 'boundary (16-84 %)'
