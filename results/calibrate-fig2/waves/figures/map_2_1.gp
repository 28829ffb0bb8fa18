set terminal pngcairo size 1200,520 font 'sans,10' noenhanced
set output 'map_2_1.png'
set datafile separator ','
set key autotitle columnhead
set multiplot layout 1,2 title 'calibrate-fig2; wave 2; level haff_werner'
set xlabel 'ln drive_speed'
set xrange [-0.356675:0.336472]
set ylabel 'grains.count'
set yrange [600:1600]
set cbrange [0:6]
set palette defined (0 '#1a9850', 0.5 '#ffffbf', 1 '#d73027')
set title 'minimum implausibility (cut 3 at mid-scale; white: no candidate)'
plot '../map_2_1.csv' using 1:2:($4>6?6:$4) with image notitle
set cbrange [0:1]
set palette defined (0 'white', 1 '#08306b')
set title 'optical depth: share of candidates with I <= 3'
plot '../map_2_1.csv' using 1:2:5 with image notitle
unset multiplot
