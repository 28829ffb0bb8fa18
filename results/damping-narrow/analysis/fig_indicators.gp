# roll indicators and wall flow against gamma_n: grey = seeds (own standard errors), black = seed means (errors over seeds); lines: located transitions
# grainshake analysis (git 803946b69334, 2026-12-25T11:42:18Z) of results/damping-narrow
# method: binning
# options: cell=stored; columns.bulk_x=7.5; columns.surface_x=22.5; columns.width=2; bottom=6; surface.band=4; surface.fraction=0.5; significance=2; bootstrap.count=1000; bootstrap.seed=1; kernel.type=binning; kernel.width=auto; kernel.cutoff=auto; pattern.threshold=0.2; pattern.min_cells=3; pattern.significance=3; figures=true; particles.colour=radius; particles.run=auto; fig1.base=10000; fig1.count=9; fig1.min_phi=0.5; units=interval; kind=damping; collisions=(none); responses=default; gsa.method=from the blocks; gsa.confidence=0.95; gsa.levels=sweep; classes.bins=4; classes.rank_by=auto
# Re-run in this folder with: gnuplot fig_indicators.gp
set terminal pngcairo size 900,1150 enhanced font 'Sans,10'
set output 'fig_indicators.png'
set multiplot layout 3,1
set logscale x
set xrange [12500:40]
set xzeroaxis lt -1
set key top right opaque box
set grid
set xtics ('10000' 10000, '8330' 8330.175, '6939' 6939.182, '5780' 5780.46, '4815' 4815.225, '4011' 4011.167, '3341' 3341.372, '2783' 2783.421, '2319' 2318.639, '1931' 1931.467, '1609' 1608.946, '1340' 1340.28, '1116' 1116.477, '930' 930.0446, '775' 774.7435, '645' 645.3749, '538' 537.6086, '448' 447.8374, '373' 373.0564, '311' 310.7625, '259' 258.8706, '216' 215.6438, '180' 179.635, '150' 149.6391, '125' 124.652, '104' 103.8373, '86.5' 86.4983, '72.1' 72.0546, '60' 60.02275, '50' 50) rotate by 45 right
set mxtics 1
set bmargin 5
set lmargin 11
set rmargin 5
set xlabel '{/Symbol g}_n (decreasing)'
set ylabel 'S (cm per snapshot interval)'
set title 'surface-roll indicator S (top 4 cm at x = 22.5): > 0 surface rolls'
set label 'S: absent' at graph 0.02, graph 0.12 tc rgb 'red' front
set label 'P_{cw}: absent' at graph 0.02, graph 0.05 tc rgb 'blue' front
plot 'indicators_runs.dat' using 1:2:3 with yerrorbars pt 6 ps 0.6 lc rgb 'grey60' title 'seeds', 'indicators_mean.dat' using 1:2:3 with yerrorlines pt 7 lc rgb 'black' title 'seed mean'
unset arrow
unset label
unset object
set ylabel 'D (cm per snapshot interval)'
set title 'bulk-roll indicator D (downward flow at x = 7.5, debiased): < 0 bulk rolls'
set label 'D_{ho}: undetermined' at graph 0.02, graph 0.12 tc rgb 'red' front
set label 'P_{ccw}: absent' at graph 0.02, graph 0.05 tc rgb 'blue' front
plot 'indicators_runs.dat' using 1:4:5 with yerrorbars pt 6 ps 0.6 lc rgb 'grey60' title 'seeds', 'indicators_mean.dat' using 1:4:5 with yerrorlines pt 7 lc rgb 'black' title 'seed mean'
unset arrow
unset label
unset object
set ylabel 'W (cm per snapshot interval)'
set title 'wall flow W (mean u_y over the bed at x = 7.5): > 0 up along the walls, < 0 down'
set object 1 rect from 870.314, graph 0 to 1067.107, graph 1 front fc rgb 'dark-green' fs transparent solid 0.12 noborder
set arrow from 969.2649, graph 0 to 969.2649, graph 1 nohead lc rgb 'dark-green' lw 2 dt 2 front
set label 'W: 969' at 969.2649, graph 0.12 offset 0.5,0 tc rgb 'dark-green' front
plot 'indicators_runs.dat' using 1:8:9 with yerrorbars pt 6 ps 0.6 lc rgb 'grey60' title 'seeds', 'indicators_mean.dat' using 1:7:8 with yerrorlines pt 7 lc rgb 'black' title 'seed mean'
unset multiplot
