# eta = 1 - eps^2 at v = 2 pi f A: lines exact ODE, dashed paper formula, points engine collision; red/blue lines: located transitions
# grainshake analysis (git 3b6364d72d9c-dirty, 2026-12-25T15:41:33Z) of results/calibrate-fig2-confirm2
# method: binning
# options: cell=stored; columns.bulk_x=7.7179249; columns.surface_x=23.1537747; columns.width=2; bottom=6; surface.band=4; surface.fraction=0.5; significance=2; bootstrap.count=1000; bootstrap.seed=1; kernel.type=binning; kernel.width=auto; kernel.cutoff=auto; pattern.threshold=0.2; pattern.min_cells=3; pattern.significance=3; figures=true; particles.colour=radius; particles.run=auto; fig1.base=10000; fig1.count=9; fig1.min_phi=0.5; units=interval; kind=damping; collisions=(none); responses=default; gsa.method=from the blocks; gsa.confidence=0.95; gsa.levels=sweep; classes.bins=4; classes.rank_by=auto
# Re-run in this folder with: gnuplot fig_eta.gp
set terminal pngcairo size 900,650 enhanced font 'Sans,10'
set output 'fig_eta.png'
set logscale xy
set xrange [40:25000]
set grid
set key top left opaque box
set xlabel '{/Symbol g}_n'
set ylabel '{/Symbol h} = 1 - {/Symbol e}^2'
set xtics ('20000' 20000, '10278' 10278.09, '5282' 5281.952, '2714' 2714.418, '1395' 1394.951, '717' 716.8712, '368' 368.4031, '189' 189.324, '97.3' 97.29439, '50' 50) rotate by 45 right
set mxtics 1
set bmargin 5
set lmargin 11
set rmargin 5
set title sprintf('relative energy loss at v = %.1f cm/s', 278.1479)
set label 'S: undetermined' at graph 0.02, graph 0.1 tc rgb 'red' front
set label 'D_{ho}: undetermined' at graph 0.02, graph 0.15 tc rgb 'red' front
plot 'fig_eta.dat' index 0 using 1:4 with lines lw 2 lc 1 title 'pair R = 0.6', '' index 0 using 1:2 with lines dt 2 lc 1 notitle, '' index 0 using 1:5 with points pt 7 ps 0.6 lc 1 notitle, \
     'fig_eta.dat' index 1 using 1:4 with lines lw 2 lc 2 title 'pair R = 1', '' index 1 using 1:2 with lines dt 2 lc 2 notitle, '' index 1 using 1:5 with points pt 7 ps 0.6 lc 2 notitle, \
     'fig_eta.dat' index 2 using 1:4 with lines lw 2 lc 3 title 'pair R = 1.4', '' index 2 using 1:2 with lines dt 2 lc 3 notitle, '' index 2 using 1:5 with points pt 7 ps 0.6 lc 3 notitle, \
     'fig_eta.dat' index 3 using 1:4 with lines lw 2 lc 4 title 'wall R = 0.6', '' index 3 using 1:2 with lines dt 2 lc 4 notitle, '' index 3 using 1:5 with points pt 7 ps 0.6 lc 4 notitle, \
     'fig_eta.dat' index 4 using 1:4 with lines lw 2 lc 5 title 'wall R = 1', '' index 4 using 1:2 with lines dt 2 lc 5 notitle, '' index 4 using 1:5 with points pt 7 ps 0.6 lc 5 notitle, \
     'fig_eta.dat' index 5 using 1:4 with lines lw 2 lc 6 title 'wall R = 1.4', '' index 5 using 1:2 with lines dt 2 lc 6 notitle, '' index 5 using 1:5 with points pt 7 ps 0.6 lc 6 notitle, \
     NaN with lines lw 2 lc rgb 'black' title 'solid: exact ODE', NaN with lines dt 2 lc rgb 'black' title 'dashed: paper formula', NaN with points pt 7 lc rgb 'black' title 'points: engine collision'
