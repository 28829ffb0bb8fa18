# order parameters of the seed-pooled flow (topology.csv, level point) against gamma_n: cell amplitudes G with +-1 se bands, areas of the significant cells, depth of the surface cells, dominance Q with its +-1 se band; last panel: the paper's column readings (seed means with their errors); vertical lines and shaded bands: the step-fit transitions and their 68 % intervals
# grainshake analysis (git 3b6364d72d9c-dirty, 2026-12-25T15:41:33Z) of results/calibrate-fig2-confirm2
# method: binning
# options: cell=stored; columns.bulk_x=7.7179249; columns.surface_x=23.1537747; columns.width=2; bottom=6; surface.band=4; surface.fraction=0.5; significance=2; bootstrap.count=1000; bootstrap.seed=1; kernel.type=binning; kernel.width=auto; kernel.cutoff=auto; pattern.threshold=0.2; pattern.min_cells=3; pattern.significance=3; figures=true; particles.colour=radius; particles.run=auto; fig1.base=10000; fig1.count=9; fig1.min_phi=0.5; units=interval; kind=damping; collisions=(none); responses=default; gsa.method=from the blocks; gsa.confidence=0.95; gsa.levels=sweep; classes.bins=4; classes.rank_by=auto
# Re-run in this folder with: gnuplot order_parameters.gp
set terminal pngcairo size 900,1750 enhanced font 'Sans,10'
set output 'order_parameters.png'
set multiplot layout 5,1
set logscale x
set xrange [25000:40]
set grid
set xtics ('20000' 20000, '10278' 10278.09, '5282' 5281.952, '2714' 2714.418, '1395' 1394.951, '717' 716.8712, '368' 368.4031, '189' 189.324, '97.3' 97.29439, '50' 50) rotate by 45 right
set mxtics 1
set bmargin 5
set lmargin 11
set rmargin 5
set rmargin 24
set key outside right top Left reverse
set xlabel '{/Symbol g}_n (decreasing)'
set yrange [0:17.92062]
set ylabel 'G (g per interval)'
set title 'cell amplitudes: G_s (clockwise, at the surface), G_b (counter-clockwise, bulk)'
set object 1 rect from 93.28108, graph 0 to 530.8879, graph 1 front fc rgb 'red' fs transparent solid 0.12 noborder
set arrow from 175.7639, graph 0 to 175.7639, graph 1 nohead lc rgb 'red' lw 2 dt 2 front
set label 'G_{s}: 176' at 175.7639, graph 0.92 offset 0.5,0 tc rgb 'red' front
set object 2 rect from 1062.779, graph 0 to 1599.469, graph 1 front fc rgb 'blue' fs transparent solid 0.12 noborder
set arrow from 1321.821, graph 0 to 1321.821, graph 1 nohead lc rgb 'blue' lw 2 dt 3 front
set label 'G_{b}: 1322' at 1321.821, graph 0.82 offset 0.5,0 tc rgb 'blue' front
set label 'Q: absent' at graph 0.02, graph 0.72 tc rgb 'dark-green' front
set object 3 rect from 1060.409, graph 0 to 1545.434, graph 1 front fc rgb 'purple' fs transparent solid 0.12 noborder
set arrow from 1395.269, graph 0 to 1395.269, graph 1 nohead lc rgb 'purple' lw 2 dt 4 front
set label 'G_{b}: 1395' at 1395.269, graph 0.72 offset 0.5,0 tc rgb 'purple' front
plot 'order_parameters.dat' using 1:($3-$4):($3+$4) with filledcurves fs transparent solid 0.25 noborder lc rgb 'dark-orange' title 'G_s ± se', '' using 1:3 with linespoints pt 7 ps 0.5 lw 1.5 lc rgb 'dark-orange' title 'G_s', '' using 1:($5-$6):($5+$6) with filledcurves fs transparent solid 0.25 noborder lc rgb 'steelblue' title 'G_b ± se', '' using 1:5 with linespoints pt 7 ps 0.5 lw 1.5 lc rgb 'steelblue' title 'G_b'
unset arrow
unset label
unset object
set yrange [0:728.0333]
set ylabel 'area (cm^2)'
set title 'areas of the significant cells'
set object 4 rect from 93.28108, graph 0 to 530.8879, graph 1 front fc rgb 'red' fs transparent solid 0.12 noborder
set arrow from 175.7639, graph 0 to 175.7639, graph 1 nohead lc rgb 'red' lw 2 dt 2 front
set label 'G_{s}: 176' at 175.7639, graph 0.92 offset 0.5,0 tc rgb 'red' front
set object 5 rect from 1062.779, graph 0 to 1599.469, graph 1 front fc rgb 'blue' fs transparent solid 0.12 noborder
set arrow from 1321.821, graph 0 to 1321.821, graph 1 nohead lc rgb 'blue' lw 2 dt 3 front
set label 'G_{b}: 1322' at 1321.821, graph 0.82 offset 0.5,0 tc rgb 'blue' front
set label 'Q: absent' at graph 0.02, graph 0.72 tc rgb 'dark-green' front
set object 6 rect from 1060.409, graph 0 to 1545.434, graph 1 front fc rgb 'purple' fs transparent solid 0.12 noborder
set arrow from 1395.269, graph 0 to 1395.269, graph 1 nohead lc rgb 'purple' lw 2 dt 4 front
set label 'G_{b}: 1395' at 1395.269, graph 0.72 offset 0.5,0 tc rgb 'purple' front
plot 'order_parameters.dat' using 1:7 with linespoints pt 7 ps 0.5 lw 1.5 lc rgb 'dark-orange' title 'surface cells', '' using 1:8 with linespoints pt 7 ps 0.5 lw 1.5 lc rgb 'steelblue' title 'bulk cells'
unset arrow
unset label
unset object
set yrange [0:22.22867]
set ylabel 'depth (cm)'
set title 'how deep below the surface the surface cells reach'
set object 7 rect from 93.28108, graph 0 to 530.8879, graph 1 front fc rgb 'red' fs transparent solid 0.12 noborder
set arrow from 175.7639, graph 0 to 175.7639, graph 1 nohead lc rgb 'red' lw 2 dt 2 front
set label 'G_{s}: 176' at 175.7639, graph 0.92 offset 0.5,0 tc rgb 'red' front
set object 8 rect from 1062.779, graph 0 to 1599.469, graph 1 front fc rgb 'blue' fs transparent solid 0.12 noborder
set arrow from 1321.821, graph 0 to 1321.821, graph 1 nohead lc rgb 'blue' lw 2 dt 3 front
set label 'G_{b}: 1322' at 1321.821, graph 0.82 offset 0.5,0 tc rgb 'blue' front
set label 'Q: absent' at graph 0.02, graph 0.72 tc rgb 'dark-green' front
set object 9 rect from 1060.409, graph 0 to 1545.434, graph 1 front fc rgb 'purple' fs transparent solid 0.12 noborder
set arrow from 1395.269, graph 0 to 1395.269, graph 1 nohead lc rgb 'purple' lw 2 dt 4 front
set label 'G_{b}: 1395' at 1395.269, graph 0.72 offset 0.5,0 tc rgb 'purple' front
plot 'order_parameters.dat' using 1:9 with linespoints pt 7 ps 0.5 lw 1.5 lc rgb 'dark-orange' title 'surface cells'
unset arrow
unset label
unset object
set ylabel 'Q'
set yrange [-1.05:1.05]
set xzeroaxis lt -1
set title 'dominance Q = (G_s - G_b) / (G_s + G_b): > 0 the surface cell outweighs the bulk cell'
set object 10 rect from 93.28108, graph 0 to 530.8879, graph 1 front fc rgb 'red' fs transparent solid 0.12 noborder
set arrow from 175.7639, graph 0 to 175.7639, graph 1 nohead lc rgb 'red' lw 2 dt 2 front
set label 'G_{s}: 176' at 175.7639, graph 0.92 offset 0.5,0 tc rgb 'red' front
set object 11 rect from 1062.779, graph 0 to 1599.469, graph 1 front fc rgb 'blue' fs transparent solid 0.12 noborder
set arrow from 1321.821, graph 0 to 1321.821, graph 1 nohead lc rgb 'blue' lw 2 dt 3 front
set label 'G_{b}: 1322' at 1321.821, graph 0.82 offset 0.5,0 tc rgb 'blue' front
set label 'Q: absent' at graph 0.02, graph 0.72 tc rgb 'dark-green' front
set object 12 rect from 1060.409, graph 0 to 1545.434, graph 1 front fc rgb 'purple' fs transparent solid 0.12 noborder
set arrow from 1395.269, graph 0 to 1395.269, graph 1 nohead lc rgb 'purple' lw 2 dt 4 front
set label 'G_{b}: 1395' at 1395.269, graph 0.72 offset 0.5,0 tc rgb 'purple' front
plot 'order_parameters.dat' using 1:($10-$11):($10+$11) with filledcurves fs transparent solid 0.25 noborder lc rgb 'grey50' title 'Q ± se', '' using 1:10 with linespoints pt 7 ps 0.5 lw 1.5 lc rgb 'black' title 'Q'
unset arrow
unset label
unset object
set yrange [-0.352253:0.1502637]
set ylabel 'cm per interval'
set title "the paper's column readings: S (u_x, top 4 cm at x = 23.15377), D_{ho} (downward u_y at x = 7.717925)"
set object 13 rect from 2870.335, graph 0 to 4604.209, graph 1 front fc rgb 'red' fs transparent solid 0.12 noborder
set arrow from 3707.39, graph 0 to 3707.39, graph 1 nohead lc rgb 'red' lw 2 dt 2 front
set label 'S: 3707' at 3707.39, graph 0.92 offset 0.5,0 tc rgb 'red' front
set object 14 rect from 969.5693, graph 0 to 1512.101, graph 1 front fc rgb 'blue' fs transparent solid 0.12 noborder
set arrow from 1285.633, graph 0 to 1285.633, graph 1 nohead lc rgb 'blue' lw 2 dt 3 front
set label 'D_{ho}: 1286' at 1285.633, graph 0.82 offset 0.5,0 tc rgb 'blue' front
plot 'order_parameters_columns.dat' using 1:($3-$4):($3+$4) with filledcurves fs transparent solid 0.25 noborder lc rgb 'dark-orange' title 'S ± se', '' using 1:3 with linespoints pt 7 ps 0.5 lw 1.5 lc rgb 'dark-orange' title 'S', 'order_parameters_columns.dat' using 1:($5-$6):($5+$6) with filledcurves fs transparent solid 0.25 noborder lc rgb 'steelblue' title 'D_{ho} ± se', '' using 1:5 with linespoints pt 7 ps 0.5 lw 1.5 lc rgb 'steelblue' title 'D_{ho}'
unset multiplot
