# Fig. 1-like: seed-pooled displacement field per snapshot interval (container frame); arrows scaled by S_k (edit to restyle); dashed: surface
# grainshake analysis (git d18c3dbab8e5-dirty, 2026-12-13T17:16:16Z) of results/damping-narrow
# method: binning
# options: cell=stored; columns.bulk_x=7.5; columns.surface_x=22.5; columns.width=2; bottom=6; surface.band=4; surface.fraction=0.5; significance=2; bootstrap.count=1000; bootstrap.seed=1; kernel.type=binning; kernel.width=1; kernel.cutoff=3; pattern.threshold=0.2; pattern.min_cells=3; pattern.significance=3; figures=true; particles.colour=radius; particles.run=auto; fig1.base=10000; fig1.count=9; kind=damping; collisions=(none)
# Re-run in this folder with: gnuplot fig1_fields.gp
set terminal pngcairo size 1440,1591 enhanced font 'Sans,10'
set output 'fig1_fields.png'
set multiplot layout 3,3 title 'cycle-averaged displacement field (binning)'
unset key
set size ratio -1
set xrange [0:75]
set yrange [0:69.91507]
set xlabel 'x (cm)'
set ylabel 'y (cm)'
S_1 = 0.7550218
set title sprintf('{/Symbol g}_n = %g (nearest to 10000/2^{0}), %d seeds', 10000, 3)
plot 'fig1_panel1.dat' using 1:2:($3*S_1):($4*S_1) with vectors head size 0.6,20 filled lc rgb 'black', 'fig1_panel1_surface.dat' using 1:2 with lines dt 2 lc rgb 'grey40'
S_2 = 0.7854754
set title sprintf('{/Symbol g}_n = %g (nearest to 10000/2^{1}), %d seeds', 4815.225, 3)
plot 'fig1_panel2.dat' using 1:2:($3*S_2):($4*S_2) with vectors head size 0.6,20 filled lc rgb 'black', 'fig1_panel2_surface.dat' using 1:2 with lines dt 2 lc rgb 'grey40'
S_3 = 0.8258358
set title sprintf('{/Symbol g}_n = %g (nearest to 10000/2^{2}), %d seeds', 2318.639, 3)
plot 'fig1_panel3.dat' using 1:2:($3*S_3):($4*S_3) with vectors head size 0.6,20 filled lc rgb 'black', 'fig1_panel3_surface.dat' using 1:2 with lines dt 2 lc rgb 'grey40'
S_4 = 0.8326511
set title sprintf('{/Symbol g}_n = %g (nearest to 10000/2^{3}), %d seeds', 1340.28, 3)
plot 'fig1_panel4.dat' using 1:2:($3*S_4):($4*S_4) with vectors head size 0.6,20 filled lc rgb 'black', 'fig1_panel4_surface.dat' using 1:2 with lines dt 2 lc rgb 'grey40'
S_5 = 0.8248252
set title sprintf('{/Symbol g}_n = %g (nearest to 10000/2^{4}), %d seeds', 645.3749, 3)
plot 'fig1_panel5.dat' using 1:2:($3*S_5):($4*S_5) with vectors head size 0.6,20 filled lc rgb 'black', 'fig1_panel5_surface.dat' using 1:2 with lines dt 2 lc rgb 'grey40'
S_6 = 0.8420323
set title sprintf('{/Symbol g}_n = %g (nearest to 10000/2^{5}), %d seeds', 310.7625, 3)
plot 'fig1_panel6.dat' using 1:2:($3*S_6):($4*S_6) with vectors head size 0.6,20 filled lc rgb 'black', 'fig1_panel6_surface.dat' using 1:2 with lines dt 2 lc rgb 'grey40'
S_7 = 0.8554046
set title sprintf('{/Symbol g}_n = %g (nearest to 10000/2^{6}), %d seeds', 149.6391, 3)
plot 'fig1_panel7.dat' using 1:2:($3*S_7):($4*S_7) with vectors head size 0.6,20 filled lc rgb 'black', 'fig1_panel7_surface.dat' using 1:2 with lines dt 2 lc rgb 'grey40'
S_8 = 0.8283125
set title sprintf('{/Symbol g}_n = %g (nearest to 10000/2^{7}), %d seeds', 72.0546, 3)
plot 'fig1_panel8.dat' using 1:2:($3*S_8):($4*S_8) with vectors head size 0.6,20 filled lc rgb 'black', 'fig1_panel8_surface.dat' using 1:2 with lines dt 2 lc rgb 'grey40'
S_9 = 0.775919
set title sprintf('{/Symbol g}_n = %g (nearest to 10000/2^{8}), %d seeds', 50, 3)
plot 'fig1_panel9.dat' using 1:2:($3*S_9):($4*S_9) with vectors head size 0.6,20 filled lc rgb 'black', 'fig1_panel9_surface.dat' using 1:2 with lines dt 2 lc rgb 'grey40'
unset multiplot
