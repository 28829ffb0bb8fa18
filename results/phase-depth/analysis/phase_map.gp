set terminal pngcairo size 900,640 font 'sans,11' noenhanced
set output 'phase_map.png'
set logscale x
set xrange [35.7143:14000]
set yrange [49.8:125.2]
set xlabel 'material.gamma_n'
set ylabel 'container.width'
set rmargin 28
set label 1 sprintf('h/L %.2f, v* %.2f', 1.55321, 1.08199) at graph 1.02, first 55 left
set label 2 sprintf('h/L %.2f, v* %.2f', 1.08118, 0.995288) at graph 1.02, first 65 left
set label 3 sprintf('h/L %.2f, v* %.2f', 0.795574, 0.926563) at graph 1.02, first 75 left
set label 4 sprintf('h/L %.2f, v* %.2f', 0.585578, 0.860292) at graph 1.02, first 87 left
set label 5 sprintf('h/L %.2f, v* %.2f', 0.44176, 0.802427) at graph 1.02, first 100 left
set label 6 sprintf('h/L %.2f, v* %.2f', 0.309741, 0.732512) at graph 1.02, first 120 left
set title 'wall flow at the column x = 0.1 L (95 % t-test over seeds)'
set key below horizontal
plot 'phase_map.dat' using 1:($3==0?$2:1/0) with points pt 7 ps 2.2 lc rgb '#2166ac' title 'down (bulk rolls)', \
     'phase_map.dat' using 1:($3==1?$2:1/0) with points pt 7 ps 2.2 lc rgb '#b2182b' title 'up (surface-type rolls)', \
     'phase_map.dat' using 1:($3==2?$2:1/0) with points pt 6 ps 2.2 lc rgb '#777777' title 'undetermined', \
     'phase_boundaries.dat' using 1:2:3:4 with xerrorbars pt 2 ps 1.5 lc rgb 'black' title 'boundary (16-84 %)'
