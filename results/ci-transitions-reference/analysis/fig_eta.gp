# eta = 1 - eps^2 at v = 2 pi f A: lines exact ODE, dashed paper formula, points engine collision; red/blue lines: located transitions
# grainshake analysis (git 32644f682a84, 2026-12-18T07:52:00Z) of results/ci-transitions-reference
# method: binning
# options: cell=stored; columns.bulk_x=4; columns.surface_x=12; columns.width=2; bottom=6; surface.band=4; surface.fraction=0.5; significance=2; bootstrap.count=1000; bootstrap.seed=1; kernel.type=binning; kernel.width=1; kernel.cutoff=3; pattern.threshold=0.2; pattern.min_cells=3; pattern.significance=3; figures=true; particles.colour=radius; particles.run=auto; fig1.base=10000; fig1.count=9; kind=damping; collisions=(none); responses=default; gsa.method=from the blocks; gsa.confidence=0.95; gsa.levels=sweep; classes.bins=4; classes.rank_by=auto
# Re-run in this folder with: gnuplot fig_eta.gp
set terminal pngcairo size 900,650 enhanced font 'Sans,10'
set output 'fig_eta.png'
set logscale xy
set xrange [80:12500]
set grid
set key top left
set xlabel '{/Symbol g}_n'
set ylabel '{/Symbol h} = 1 - {/Symbol e}^2'
set title sprintf('relative energy loss at v = %.1f cm/s', 158.4398)
set label 'S: absent' at graph 0.02, graph 0.1 tc rgb 'red' front
set label 'D: absent' at graph 0.02, graph 0.15 tc rgb 'red' front
plot 'fig_eta.dat' index 0 using 1:4 with lines lw 2 lc 1 title 'pair R = 0.6 exact', '' index 0 using 1:2 with lines dt 2 lc 1 notitle, '' index 0 using 1:5 with points pt 7 ps 0.6 lc 1 notitle, \
     'fig_eta.dat' index 1 using 1:4 with lines lw 2 lc 2 title 'pair R = 1 exact', '' index 1 using 1:2 with lines dt 2 lc 2 notitle, '' index 1 using 1:5 with points pt 7 ps 0.6 lc 2 notitle, \
     'fig_eta.dat' index 2 using 1:4 with lines lw 2 lc 3 title 'pair R = 1.4 exact', '' index 2 using 1:2 with lines dt 2 lc 3 notitle, '' index 2 using 1:5 with points pt 7 ps 0.6 lc 3 notitle, \
     'fig_eta.dat' index 3 using 1:4 with lines lw 2 lc 4 title 'wall R = 0.6 exact', '' index 3 using 1:2 with lines dt 2 lc 4 notitle, '' index 3 using 1:5 with points pt 7 ps 0.6 lc 4 notitle, \
     'fig_eta.dat' index 4 using 1:4 with lines lw 2 lc 5 title 'wall R = 1 exact', '' index 4 using 1:2 with lines dt 2 lc 5 notitle, '' index 4 using 1:5 with points pt 7 ps 0.6 lc 5 notitle, \
     'fig_eta.dat' index 5 using 1:4 with lines lw 2 lc 6 title 'wall R = 1.4 exact', '' index 5 using 1:2 with lines dt 2 lc 6 notitle, '' index 5 using 1:5 with points pt 7 ps 0.6 lc 6 notitle
