# Fig. 1-like: seed-pooled displacement field (cm per snapshot interval, container frame); arrows scaled by S_k (edit to restyle), red arrow: scale key; dashed: surface; grey +: cells below 0.5 x the bed's median solid fraction (masked)
# grainshake analysis (git fd312debbf64, 2026-12-18T17:42:41Z) of results/damping-narrow-low
# method: binning
# options: cell=stored; columns.bulk_x=7.5; columns.surface_x=22.5; columns.width=2; bottom=6; surface.band=4; surface.fraction=0.5; significance=2; bootstrap.count=1000; bootstrap.seed=1; kernel.type=binning; kernel.width=auto; kernel.cutoff=auto; pattern.threshold=0.2; pattern.min_cells=3; pattern.significance=3; figures=true; particles.colour=radius; particles.run=auto; fig1.base=10000; fig1.count=9; fig1.min_phi=0.5; units=interval; kind=damping; collisions=(none); responses=default; gsa.method=from the blocks; gsa.confidence=0.95; gsa.levels=sweep; classes.bins=4; classes.rank_by=auto
# Re-run in this folder with: gnuplot fig1_fields.gp
set terminal pngcairo size 480,510 enhanced font 'Sans,10'
set output 'fig1_fields.png'
set multiplot layout 1,1 title 'cycle-averaged displacement field (binning; cm per snapshot interval; red: arrow-scale key; grey +: masked dilute cells)'
unset key
set size ratio -1
set xrange [0:75]
set yrange [0:62.50075]
set xlabel 'x (cm)'
set ylabel 'y (cm)'
S_1 = 3.145008
set title sprintf('{/Symbol g}_n = %g (nearest to 10000/2^{8}), %d seeds', 31.54787, 6)
plot 'fig1_panel1.dat' using 1:2:($3*S_1):($4*S_1) with vectors head size 0.6,20 filled lc rgb 'black', 'fig1_panel1_surface.dat' using 1:2 with lines dt 2 lc rgb 'grey40', 'fig1_panel1_masked.dat' using 1:2 with points pt 1 ps 0.4 lc rgb 'grey70', 'fig1_panel1_key.dat' using 1:2:($3*S_1):4 with vectors head size 0.6,20 filled lw 2 lc rgb 'red', 'fig1_panel1_key.dat' using ($1+$3*S_1):2:5 with labels left offset 0.5,0 tc rgb 'red'
unset multiplot
