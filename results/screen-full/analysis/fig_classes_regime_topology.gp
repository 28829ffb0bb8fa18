# regime_topology over the two top factors per grid point; re-run in this folder with: gnuplot fig_classes_regime_topology.gp
set terminal pngcairo size 1320,720 noenhanced font 'Sans,9'
set output 'fig_classes_regime_topology.png'
set multiplot layout 2,3 title 'regime_topology (results/screen-full)'
set grid
set key below
unset logscale
set autoscale
set xtics autofreq
set ytics autofreq
set title 'material.gamma_n=10000'
set xlabel 'drive_speed'
set ylabel 'container.material.mu'
plot 'fig_classes_regime_topology.dat' index 0 using 1:2 with points pt 7 ps 1.2 lc 1 title 'none', 'fig_classes_regime_topology.dat' index 1 using 1:2 with points pt 7 ps 1.2 lc 2 title 'surface rolls only', 'fig_classes_regime_topology.dat' index 2 using 1:2 with points pt 7 ps 1.2 lc 3 title 'undetermined'
unset logscale
set autoscale
set xtics autofreq
set ytics autofreq
set title 'material.gamma_n=2000'
set xlabel 'drive_speed'
set ylabel 'container.material.mu'
plot 'fig_classes_regime_topology.dat' index 3 using 1:2 with points pt 7 ps 1.2 lc 1 title 'none', 'fig_classes_regime_topology.dat' index 4 using 1:2 with points pt 7 ps 1.2 lc 2 title 'surface rolls only', 'fig_classes_regime_topology.dat' index 5 using 1:2 with points pt 7 ps 1.2 lc 3 title 'undetermined'
unset logscale
set autoscale
set xtics autofreq
set ytics autofreq
set logscale y
set title 'material.gamma_n=200'
set xlabel 'drive_speed'
set ylabel 'material.gamma_s'
plot 'fig_classes_regime_topology.dat' index 6 using 1:2 with points pt 7 ps 1.2 lc 1 title 'none', 'fig_classes_regime_topology.dat' index 7 using 1:2 with points pt 7 ps 1.2 lc 2 title 'surface rolls only', 'fig_classes_regime_topology.dat' index 8 using 1:2 with points pt 7 ps 1.2 lc 3 title 'undetermined'
unset logscale
set autoscale
set xtics autofreq
set ytics autofreq
set yrange [-0.5:2.5]
set ytics ('cundall_strack' 0, 'haff_werner' 1, 'haff_werner_paper_slip' 2)
set title 'material.gamma_n=50'
set xlabel 'drive_speed'
set ylabel 'material.tangential'
plot 'fig_classes_regime_topology.dat' index 9 using 1:2 with points pt 7 ps 1.2 lc 1 title 'none', 'fig_classes_regime_topology.dat' index 10 using 1:2 with points pt 7 ps 1.2 lc 2 title 'surface rolls only', 'fig_classes_regime_topology.dat' index 11 using 1:2 with points pt 7 ps 1.2 lc 3 title 'undetermined'
unset multiplot
