# roll indicators and wall flow against gamma_n: grey = seeds (own standard errors), black = seed means (errors over seeds); lines: located transitions
# grainshake analysis (git 3b6364d72d9c-dirty, 2026-12-25T15:41:33Z) of results/calibrate-fig2-confirm2
# method: binning
# options: cell=stored; columns.bulk_x=7.7179249; columns.surface_x=23.1537747; columns.width=2; bottom=6; surface.band=4; surface.fraction=0.5; significance=2; bootstrap.count=1000; bootstrap.seed=1; kernel.type=binning; kernel.width=auto; kernel.cutoff=auto; pattern.threshold=0.2; pattern.min_cells=3; pattern.significance=3; figures=true; particles.colour=radius; particles.run=auto; fig1.base=10000; fig1.count=9; fig1.min_phi=0.5; units=interval; kind=damping; collisions=(none); responses=default; gsa.method=from the blocks; gsa.confidence=0.95; gsa.levels=sweep; classes.bins=4; classes.rank_by=auto
# Re-run in this folder with: gnuplot fig_indicators.gp
set terminal pngcairo size 900,1150 enhanced font 'Sans,10'
set output 'fig_indicators.png'
set multiplot layout 3,1
set logscale x
set xrange [25000:40]
set xzeroaxis lt -1
set key top right opaque box
set grid
set xtics ('20000' 20000, '10278' 10278.09, '5282' 5281.952, '2714' 2714.418, '1395' 1394.951, '717' 716.8712, '368' 368.4031, '189' 189.324, '97.3' 97.29439, '50' 50) rotate by 45 right
set mxtics 1
set bmargin 5
set lmargin 11
set rmargin 5
set xlabel '{/Symbol g}_n (decreasing)'
set ylabel 'S (cm per snapshot interval)'
set title 'surface-roll indicator S (top 4 cm at x = 23.15377): > 0 surface rolls'
set label 'S: undetermined' at graph 0.02, graph 0.12 tc rgb 'red' front
set label 'P_{cw}: absent' at graph 0.02, graph 0.05 tc rgb 'blue' front
plot 'indicators_runs.dat' using 1:2:3 with yerrorbars pt 6 ps 0.6 lc rgb 'grey60' title 'seeds', 'indicators_mean.dat' using 1:2:3 with yerrorlines pt 7 lc rgb 'black' title 'seed mean'
unset arrow
unset label
unset object
set ylabel 'D (cm per snapshot interval)'
set title 'bulk-roll indicator D (downward flow at x = 7.717925, debiased): < 0 bulk rolls'
set label 'D_{ho}: undetermined' at graph 0.02, graph 0.12 tc rgb 'red' front
set label 'P_{ccw}: absent' at graph 0.02, graph 0.05 tc rgb 'blue' front
plot 'indicators_runs.dat' using 1:4:5 with yerrorbars pt 6 ps 0.6 lc rgb 'grey60' title 'seeds', 'indicators_mean.dat' using 1:4:5 with yerrorlines pt 7 lc rgb 'black' title 'seed mean'
unset arrow
unset label
unset object
set ylabel 'W (cm per snapshot interval)'
set title 'wall flow W (mean u_y over the bed at x = 7.717925): > 0 up along the walls, < 0 down'
set object 1 rect from 1244.106, graph 0 to 2454.632, graph 1 front fc rgb 'dark-green' fs transparent solid 0.12 noborder
set arrow from 1750.16, graph 0 to 1750.16, graph 1 nohead lc rgb 'dark-green' lw 2 dt 2 front
set label 'W: 1750' at 1750.16, graph 0.12 offset 0.5,0 tc rgb 'dark-green' front
plot 'indicators_runs.dat' using 1:8:9 with yerrorbars pt 6 ps 0.6 lc rgb 'grey60' title 'seeds', 'indicators_mean.dat' using 1:7:8 with yerrorlines pt 7 lc rgb 'black' title 'seed mean'
unset multiplot
