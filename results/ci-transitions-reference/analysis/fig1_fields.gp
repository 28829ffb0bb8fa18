# Fig. 1-like: seed-pooled displacement field per snapshot interval (container frame); arrows scaled by S_k (edit to restyle); dashed: surface
# grainshake analysis (git 32644f682a84, 2026-12-18T07:52:00Z) of results/ci-transitions-reference
# method: binning
# options: cell=stored; columns.bulk_x=4; columns.surface_x=12; columns.width=2; bottom=6; surface.band=4; surface.fraction=0.5; significance=2; bootstrap.count=1000; bootstrap.seed=1; kernel.type=binning; kernel.width=1; kernel.cutoff=3; pattern.threshold=0.2; pattern.min_cells=3; pattern.significance=3; figures=true; particles.colour=radius; particles.run=auto; fig1.base=10000; fig1.count=9; kind=damping; collisions=(none); responses=default; gsa.method=from the blocks; gsa.confidence=0.95; gsa.levels=sweep; classes.bins=4; classes.rank_by=auto
# Re-run in this folder with: gnuplot fig1_fields.gp
set terminal pngcairo size 1440,2101 enhanced font 'Sans,10'
set output 'fig1_fields.png'
set multiplot layout 3,3 title 'cycle-averaged displacement field (binning)'
unset key
set size ratio -1
set xrange [0:40]
set yrange [0:51.49393]
set xlabel 'x (cm)'
set ylabel 'y (cm)'
S_1 = 1.941808
set title sprintf('{/Symbol g}_n = %g (nearest to 10000/2^{0}), %d seeds', 10000, 6)
plot 'fig1_panel1.dat' using 1:2:($3*S_1):($4*S_1) with vectors head size 0.6,20 filled lc rgb 'black', 'fig1_panel1_surface.dat' using 1:2 with lines dt 2 lc rgb 'grey40'
S_2 = 2.102788
set title sprintf('{/Symbol g}_n = %g (nearest to 10000/2^{1}), %d seeds', 4328.761, 6)
plot 'fig1_panel2.dat' using 1:2:($3*S_2):($4*S_2) with vectors head size 0.6,20 filled lc rgb 'black', 'fig1_panel2_surface.dat' using 1:2 with lines dt 2 lc rgb 'grey40'
S_3 = 1.993881
set title sprintf('{/Symbol g}_n = %g (nearest to 10000/2^{2}), %d seeds', 2848.036, 6)
plot 'fig1_panel3.dat' using 1:2:($3*S_3):($4*S_3) with vectors head size 0.6,20 filled lc rgb 'black', 'fig1_panel3_surface.dat' using 1:2 with lines dt 2 lc rgb 'grey40'
S_4 = 2.015644
set title sprintf('{/Symbol g}_n = %g (nearest to 10000/2^{3}), %d seeds', 1232.847, 6)
plot 'fig1_panel4.dat' using 1:2:($3*S_4):($4*S_4) with vectors head size 0.6,20 filled lc rgb 'black', 'fig1_panel4_surface.dat' using 1:2 with lines dt 2 lc rgb 'grey40'
S_5 = 1.867968
set title sprintf('{/Symbol g}_n = %g (nearest to 10000/2^{4}), %d seeds', 533.6699, 6)
plot 'fig1_panel5.dat' using 1:2:($3*S_5):($4*S_5) with vectors head size 0.6,20 filled lc rgb 'black', 'fig1_panel5_surface.dat' using 1:2 with lines dt 2 lc rgb 'grey40'
S_6 = 1.862574
set title sprintf('{/Symbol g}_n = %g (nearest to 10000/2^{5}), %d seeds', 351.1192, 6)
plot 'fig1_panel6.dat' using 1:2:($3*S_6):($4*S_6) with vectors head size 0.6,20 filled lc rgb 'black', 'fig1_panel6_surface.dat' using 1:2 with lines dt 2 lc rgb 'grey40'
S_7 = 1.691215
set title sprintf('{/Symbol g}_n = %g (nearest to 10000/2^{6}), %d seeds', 151.9911, 6)
plot 'fig1_panel7.dat' using 1:2:($3*S_7):($4*S_7) with vectors head size 0.6,20 filled lc rgb 'black', 'fig1_panel7_surface.dat' using 1:2 with lines dt 2 lc rgb 'grey40'
S_8 = 1.624188
set title sprintf('{/Symbol g}_n = %g (nearest to 10000/2^{7}), %d seeds', 100, 6)
plot 'fig1_panel8.dat' using 1:2:($3*S_8):($4*S_8) with vectors head size 0.6,20 filled lc rgb 'black', 'fig1_panel8_surface.dat' using 1:2 with lines dt 2 lc rgb 'grey40'
unset multiplot
