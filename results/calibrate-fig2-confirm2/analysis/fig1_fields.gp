# Fig. 1-like: seed-pooled displacement field (cm per snapshot interval, container frame); arrows scaled by S_k (edit to restyle), red arrow: scale key; dashed: surface; grey +: cells below 0.5 x the bed's median solid fraction (masked)
# grainshake analysis (git 3b6364d72d9c-dirty, 2026-12-25T15:41:33Z) of results/calibrate-fig2-confirm2
# method: binning
# options: cell=stored; columns.bulk_x=7.7179249; columns.surface_x=23.1537747; columns.width=2; bottom=6; surface.band=4; surface.fraction=0.5; significance=2; bootstrap.count=1000; bootstrap.seed=1; kernel.type=binning; kernel.width=auto; kernel.cutoff=auto; pattern.threshold=0.2; pattern.min_cells=3; pattern.significance=3; figures=true; particles.colour=radius; particles.run=auto; fig1.base=10000; fig1.count=9; fig1.min_phi=0.5; units=interval; kind=damping; collisions=(none); responses=default; gsa.method=from the blocks; gsa.confidence=0.95; gsa.levels=sweep; classes.bins=4; classes.rank_by=auto
# Re-run in this folder with: gnuplot fig1_fields.gp
set terminal pngcairo size 1440,1567 enhanced font 'Sans,10'
set output 'fig1_fields.png'
set multiplot layout 3,3 title 'cycle-averaged displacement field (binning; cm per snapshot interval; red: arrow-scale key; grey +: masked dilute cells)'
unset key
set size ratio -1
set xrange [0:77.17925]
set yrange [0:70.73244]
set xlabel 'x (cm)'
set ylabel 'y (cm)'
S_1 = 4.545542
set title sprintf('{/Symbol g}_n = %g (nearest to 10000/2^{0}), %d seeds', 10278.09, 6)
plot 'fig1_panel1.dat' using 1:2:($3*S_1):($4*S_1) with vectors head size 0.6,20 filled lc rgb 'black', 'fig1_panel1_surface.dat' using 1:2 with lines dt 2 lc rgb 'grey40', 'fig1_panel1_masked.dat' using 1:2 with points pt 1 ps 0.4 lc rgb 'grey70', 'fig1_panel1_key.dat' using 1:2:($3*S_1):4 with vectors head size 0.6,20 filled lw 2 lc rgb 'red', 'fig1_panel1_key.dat' using ($1+$3*S_1):2:5 with labels left offset 0.5,0 tc rgb 'red'
S_2 = 4.235508
set title sprintf('{/Symbol g}_n = %g (nearest to 10000/2^{1}), %d seeds', 5281.952, 6)
plot 'fig1_panel2.dat' using 1:2:($3*S_2):($4*S_2) with vectors head size 0.6,20 filled lc rgb 'black', 'fig1_panel2_surface.dat' using 1:2 with lines dt 2 lc rgb 'grey40', 'fig1_panel2_masked.dat' using 1:2 with points pt 1 ps 0.4 lc rgb 'grey70', 'fig1_panel2_key.dat' using 1:2:($3*S_2):4 with vectors head size 0.6,20 filled lw 2 lc rgb 'red', 'fig1_panel2_key.dat' using ($1+$3*S_2):2:5 with labels left offset 0.5,0 tc rgb 'red'
S_3 = 3.661286
set title sprintf('{/Symbol g}_n = %g (nearest to 10000/2^{2}), %d seeds', 2714.418, 6)
plot 'fig1_panel3.dat' using 1:2:($3*S_3):($4*S_3) with vectors head size 0.6,20 filled lc rgb 'black', 'fig1_panel3_surface.dat' using 1:2 with lines dt 2 lc rgb 'grey40', 'fig1_panel3_masked.dat' using 1:2 with points pt 1 ps 0.4 lc rgb 'grey70', 'fig1_panel3_key.dat' using 1:2:($3*S_3):4 with vectors head size 0.6,20 filled lw 2 lc rgb 'red', 'fig1_panel3_key.dat' using ($1+$3*S_3):2:5 with labels left offset 0.5,0 tc rgb 'red'
S_4 = 3.235993
set title sprintf('{/Symbol g}_n = %g (nearest to 10000/2^{3}), %d seeds', 1394.951, 6)
plot 'fig1_panel4.dat' using 1:2:($3*S_4):($4*S_4) with vectors head size 0.6,20 filled lc rgb 'black', 'fig1_panel4_surface.dat' using 1:2 with lines dt 2 lc rgb 'grey40', 'fig1_panel4_masked.dat' using 1:2 with points pt 1 ps 0.4 lc rgb 'grey70', 'fig1_panel4_key.dat' using 1:2:($3*S_4):4 with vectors head size 0.6,20 filled lw 2 lc rgb 'red', 'fig1_panel4_key.dat' using ($1+$3*S_4):2:5 with labels left offset 0.5,0 tc rgb 'red'
S_5 = 3.138584
set title sprintf('{/Symbol g}_n = %g (nearest to 10000/2^{4}), %d seeds', 716.8712, 6)
plot 'fig1_panel5.dat' using 1:2:($3*S_5):($4*S_5) with vectors head size 0.6,20 filled lc rgb 'black', 'fig1_panel5_surface.dat' using 1:2 with lines dt 2 lc rgb 'grey40', 'fig1_panel5_masked.dat' using 1:2 with points pt 1 ps 0.4 lc rgb 'grey70', 'fig1_panel5_key.dat' using 1:2:($3*S_5):4 with vectors head size 0.6,20 filled lw 2 lc rgb 'red', 'fig1_panel5_key.dat' using ($1+$3*S_5):2:5 with labels left offset 0.5,0 tc rgb 'red'
S_6 = 2.938178
set title sprintf('{/Symbol g}_n = %g (nearest to 10000/2^{5}), %d seeds', 368.4031, 5)
plot 'fig1_panel6.dat' using 1:2:($3*S_6):($4*S_6) with vectors head size 0.6,20 filled lc rgb 'black', 'fig1_panel6_surface.dat' using 1:2 with lines dt 2 lc rgb 'grey40', 'fig1_panel6_masked.dat' using 1:2 with points pt 1 ps 0.4 lc rgb 'grey70', 'fig1_panel6_key.dat' using 1:2:($3*S_6):4 with vectors head size 0.6,20 filled lw 2 lc rgb 'red', 'fig1_panel6_key.dat' using ($1+$3*S_6):2:5 with labels left offset 0.5,0 tc rgb 'red'
S_7 = 2.950918
set title sprintf('{/Symbol g}_n = %g (nearest to 10000/2^{6}), %d seeds', 189.324, 5)
plot 'fig1_panel7.dat' using 1:2:($3*S_7):($4*S_7) with vectors head size 0.6,20 filled lc rgb 'black', 'fig1_panel7_surface.dat' using 1:2 with lines dt 2 lc rgb 'grey40', 'fig1_panel7_masked.dat' using 1:2 with points pt 1 ps 0.4 lc rgb 'grey70', 'fig1_panel7_key.dat' using 1:2:($3*S_7):4 with vectors head size 0.6,20 filled lw 2 lc rgb 'red', 'fig1_panel7_key.dat' using ($1+$3*S_7):2:5 with labels left offset 0.5,0 tc rgb 'red'
S_8 = 2.988641
set title sprintf('{/Symbol g}_n = %g (nearest to 10000/2^{7}), %d seeds', 97.29439, 2)
plot 'fig1_panel8.dat' using 1:2:($3*S_8):($4*S_8) with vectors head size 0.6,20 filled lc rgb 'black', 'fig1_panel8_surface.dat' using 1:2 with lines dt 2 lc rgb 'grey40', 'fig1_panel8_masked.dat' using 1:2 with points pt 1 ps 0.4 lc rgb 'grey70', 'fig1_panel8_key.dat' using 1:2:($3*S_8):4 with vectors head size 0.6,20 filled lw 2 lc rgb 'red', 'fig1_panel8_key.dat' using ($1+$3*S_8):2:5 with labels left offset 0.5,0 tc rgb 'red'
S_9 = 2.833729
set title sprintf('{/Symbol g}_n = %g (nearest to 10000/2^{8}), %d seeds', 50, 5)
plot 'fig1_panel9.dat' using 1:2:($3*S_9):($4*S_9) with vectors head size 0.6,20 filled lc rgb 'black', 'fig1_panel9_surface.dat' using 1:2 with lines dt 2 lc rgb 'grey40', 'fig1_panel9_masked.dat' using 1:2 with points pt 1 ps 0.4 lc rgb 'grey70', 'fig1_panel9_key.dat' using 1:2:($3*S_9):4 with vectors head size 0.6,20 filled lw 2 lc rgb 'red', 'fig1_panel9_key.dat' using ($1+$3*S_9):2:5 with labels left offset 0.5,0 tc rgb 'red'
unset multiplot
