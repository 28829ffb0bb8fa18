set terminal pngcairo size 700,480 font 'sans,10' noenhanced
set output 'nroy.png'
set datafile separator ','
set key autotitle columnhead
set xlabel 'wave'
set ylabel 'share of the space not ruled out yet'
set yrange [0:1.05]
set xtics 1
set key top right
set xrange [0.5:5.5]
plot '../nroy.csv' using 1:2 with linespoints lw 2 pt 7 title 'all levels', '' using 1:3 with linespoints pt 6 title 'haff_werner', '' using 1:4 with linespoints pt 6 title 'cundall_strack', '' using 1:5 with linespoints pt 6 title 'haff_werner_paper_slip'
