# dominance against each factor, one colour per grid point; re-run in this folder with: gnuplot fig_scatter_dominance.gp
set terminal pngcairo size 1260,1020 noenhanced font 'Sans,9'
set output 'fig_scatter_dominance.png'
set multiplot layout 3,3 title 'dominance (morris design, results/screen-full)'
set grid
set key below
unset logscale x
unset xtics
set xtics
set autoscale x
set xlabel 'container.width'
set ylabel 'dominance'
plot 'scatter.dat' index 0 using 1:14 with points pt 7 ps 0.9 lc 1 title 'material.gamma_n=10000', 'scatter.dat' index 1 using 1:14 with points pt 7 ps 0.9 lc 2 title 'material.gamma_n=2000', 'scatter.dat' index 2 using 1:14 with points pt 7 ps 0.9 lc 3 title 'material.gamma_n=200', 'scatter.dat' index 3 using 1:14 with points pt 7 ps 0.9 lc 4 title 'material.gamma_n=50'
unset logscale x
unset xtics
set xtics
set autoscale x
set xrange [-0.5:2.5]
set xtics ('cundall_strack' 0, 'haff_werner' 1, 'haff_werner_paper_slip' 2)
set xlabel 'material.tangential'
set ylabel 'dominance'
plot 'scatter.dat' index 0 using 2:14 with points pt 7 ps 0.9 lc 1 title 'material.gamma_n=10000', 'scatter.dat' index 1 using 2:14 with points pt 7 ps 0.9 lc 2 title 'material.gamma_n=2000', 'scatter.dat' index 2 using 2:14 with points pt 7 ps 0.9 lc 3 title 'material.gamma_n=200', 'scatter.dat' index 3 using 2:14 with points pt 7 ps 0.9 lc 4 title 'material.gamma_n=50'
unset logscale x
unset xtics
set xtics
set autoscale x
set xlabel 'material.mu'
set ylabel 'dominance'
plot 'scatter.dat' index 0 using 3:14 with points pt 7 ps 0.9 lc 1 title 'material.gamma_n=10000', 'scatter.dat' index 1 using 3:14 with points pt 7 ps 0.9 lc 2 title 'material.gamma_n=2000', 'scatter.dat' index 2 using 3:14 with points pt 7 ps 0.9 lc 3 title 'material.gamma_n=200', 'scatter.dat' index 3 using 3:14 with points pt 7 ps 0.9 lc 4 title 'material.gamma_n=50'
unset logscale x
unset xtics
set xtics
set autoscale x
set xlabel 'container.material.mu'
set ylabel 'dominance'
plot 'scatter.dat' index 0 using 4:14 with points pt 7 ps 0.9 lc 1 title 'material.gamma_n=10000', 'scatter.dat' index 1 using 4:14 with points pt 7 ps 0.9 lc 2 title 'material.gamma_n=2000', 'scatter.dat' index 2 using 4:14 with points pt 7 ps 0.9 lc 3 title 'material.gamma_n=200', 'scatter.dat' index 3 using 4:14 with points pt 7 ps 0.9 lc 4 title 'material.gamma_n=50'
unset logscale x
unset xtics
set xtics
set autoscale x
set logscale x
set xlabel 'material.gamma_s'
set ylabel 'dominance'
plot 'scatter.dat' index 0 using 5:14 with points pt 7 ps 0.9 lc 1 title 'material.gamma_n=10000', 'scatter.dat' index 1 using 5:14 with points pt 7 ps 0.9 lc 2 title 'material.gamma_n=2000', 'scatter.dat' index 2 using 5:14 with points pt 7 ps 0.9 lc 3 title 'material.gamma_n=200', 'scatter.dat' index 3 using 5:14 with points pt 7 ps 0.9 lc 4 title 'material.gamma_n=50'
unset logscale x
unset xtics
set xtics
set autoscale x
set xlabel 'wall_size'
set ylabel 'dominance'
plot 'scatter.dat' index 0 using 6:14 with points pt 7 ps 0.9 lc 1 title 'material.gamma_n=10000', 'scatter.dat' index 1 using 6:14 with points pt 7 ps 0.9 lc 2 title 'material.gamma_n=2000', 'scatter.dat' index 2 using 6:14 with points pt 7 ps 0.9 lc 3 title 'material.gamma_n=200', 'scatter.dat' index 3 using 6:14 with points pt 7 ps 0.9 lc 4 title 'material.gamma_n=50'
unset logscale x
unset xtics
set xtics
set autoscale x
set xrange [-0.5:1.5]
set xtics ('flat' 0, 'particles' 1)
set xlabel 'container.bottom'
set ylabel 'dominance'
plot 'scatter.dat' index 0 using 7:14 with points pt 7 ps 0.9 lc 1 title 'material.gamma_n=10000', 'scatter.dat' index 1 using 7:14 with points pt 7 ps 0.9 lc 2 title 'material.gamma_n=2000', 'scatter.dat' index 2 using 7:14 with points pt 7 ps 0.9 lc 3 title 'material.gamma_n=200', 'scatter.dat' index 3 using 7:14 with points pt 7 ps 0.9 lc 4 title 'material.gamma_n=50'
unset logscale x
unset xtics
set xtics
set autoscale x
set xrange [-0.5:1.5]
set xtics ('grain' 0, 'pair' 1)
set xlabel 'material.wall_meff'
set ylabel 'dominance'
plot 'scatter.dat' index 0 using 8:14 with points pt 7 ps 0.9 lc 1 title 'material.gamma_n=10000', 'scatter.dat' index 1 using 8:14 with points pt 7 ps 0.9 lc 2 title 'material.gamma_n=2000', 'scatter.dat' index 2 using 8:14 with points pt 7 ps 0.9 lc 3 title 'material.gamma_n=200', 'scatter.dat' index 3 using 8:14 with points pt 7 ps 0.9 lc 4 title 'material.gamma_n=50'
unset logscale x
unset xtics
set xtics
set autoscale x
set xlabel 'drive_speed'
set ylabel 'dominance'
plot 'scatter.dat' index 0 using 9:14 with points pt 7 ps 0.9 lc 1 title 'material.gamma_n=10000', 'scatter.dat' index 1 using 9:14 with points pt 7 ps 0.9 lc 2 title 'material.gamma_n=2000', 'scatter.dat' index 2 using 9:14 with points pt 7 ps 0.9 lc 3 title 'material.gamma_n=200', 'scatter.dat' index 3 using 9:14 with points pt 7 ps 0.9 lc 4 title 'material.gamma_n=50'
unset multiplot
