# roll indicators against gamma_n: grey = seeds (own standard errors), black = seed means (errors over seeds); lines: located transitions
# grainshake analysis (git 32644f682a84, 2026-12-18T07:52:00Z) of results/ci-transitions-reference
# method: binning
# options: cell=stored; columns.bulk_x=4; columns.surface_x=12; columns.width=2; bottom=6; surface.band=4; surface.fraction=0.5; significance=2; bootstrap.count=1000; bootstrap.seed=1; kernel.type=binning; kernel.width=1; kernel.cutoff=3; pattern.threshold=0.2; pattern.min_cells=3; pattern.significance=3; figures=true; particles.colour=radius; particles.run=auto; fig1.base=10000; fig1.count=9; kind=damping; collisions=(none); responses=default; gsa.method=from the blocks; gsa.confidence=0.95; gsa.levels=sweep; classes.bins=4; classes.rank_by=auto
# Re-run in this folder with: gnuplot fig_indicators.gp
set terminal pngcairo size 900,800 enhanced font 'Sans,10'
set output 'fig_indicators.png'
set multiplot layout 2,1
set logscale x
set xrange [12500:80]
set xzeroaxis lt -1
set key top right
set grid
set xlabel '{/Symbol g}_n (decreasing)'
set ylabel 'S (cm per interval)'
set title 'surface-roll indicator S (top 4 cm at x = 12): > 0 surface rolls'
set label 'S: absent' at graph 0.02, graph 0.12 tc rgb 'red' front
set object 1 rect from 6860.624, graph 0 to 11185.44, graph 1 front fc rgb 'blue' fs transparent solid 0.12 noborder
set arrow from 8697.49, graph 0 to 8697.49, graph 1 nohead lc rgb 'blue' lw 2 dt 3 front
set label 'P_{cw}: 8697' at 8697.49, graph 0.05 offset 0.5,0 tc rgb 'blue' front
plot 'indicators_runs.dat' using 1:2:3 with yerrorbars pt 6 ps 0.6 lc rgb 'grey60' title 'seeds', 'indicators_mean.dat' using 1:2:3 with yerrorlines pt 7 lc rgb 'black' title 'seed mean'
unset arrow
unset label
unset object
set ylabel 'D (cm per interval)'
set title 'bulk-roll indicator D (downward flow at x = 4, debiased): < 0 bulk rolls'
set label 'D: absent' at graph 0.02, graph 0.12 tc rgb 'red' front
set label 'P_{ccw}: absent' at graph 0.02, graph 0.05 tc rgb 'blue' front
plot 'indicators_runs.dat' using 1:4:5 with yerrorbars pt 6 ps 0.6 lc rgb 'grey60' title 'seeds', 'indicators_mean.dat' using 1:4:5 with yerrorlines pt 7 lc rgb 'black' title 'seed mean'
unset multiplot
