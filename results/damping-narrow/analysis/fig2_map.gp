# Fig. 2-like: seed-mean displacement (cm per snapshot interval) vs height and decreasing gamma_n; white = positive (right/up), black = negative; orange: column surface; lines: transitions (red dashed: columns, blue dotted: pattern; bar at the top: total interval)
# grainshake analysis (git 803946b69334, 2026-12-25T11:42:18Z) of results/damping-narrow
# method: binning
# options: cell=stored; columns.bulk_x=7.5; columns.surface_x=22.5; columns.width=2; bottom=6; surface.band=4; surface.fraction=0.5; significance=2; bootstrap.count=1000; bootstrap.seed=1; kernel.type=binning; kernel.width=auto; kernel.cutoff=auto; pattern.threshold=0.2; pattern.min_cells=3; pattern.significance=3; figures=true; particles.colour=radius; particles.run=auto; fig1.base=10000; fig1.count=9; fig1.min_phi=0.5; units=interval; kind=damping; collisions=(none); responses=default; gsa.method=from the blocks; gsa.confidence=0.95; gsa.levels=sweep; classes.bins=4; classes.rank_by=auto
# Re-run in this folder with: gnuplot fig2_map.gp
set terminal pngcairo size 1200,560 enhanced font 'Sans,10'
set output 'fig2_map.png'
set multiplot layout 1,2
set logscale x
set xrange [12500:40]
set yrange [0:69.14362]
set palette defined (0 'black', 0.5 'grey50', 1 'white')
unset key
set xtics ('10000' 10000, '8330' 8330.175, '6939' 6939.182, '5780' 5780.46, '4815' 4815.225, '4011' 4011.167, '3341' 3341.372, '2783' 2783.421, '2319' 2318.639, '1931' 1931.467, '1609' 1608.946, '1340' 1340.28, '1116' 1116.477, '930' 930.0446, '775' 774.7435, '645' 645.3749, '538' 537.6086, '448' 447.8374, '373' 373.0564, '311' 310.7625, '259' 258.8706, '216' 215.6438, '180' 179.635, '150' 149.6391, '125' 124.652, '104' 103.8373, '86.5' 86.4983, '72.1' 72.0546, '60' 60.02275, '50' 50) rotate by 45 right
set mxtics 1
set bmargin 5
set lmargin 11
set rmargin 5
set cblabel 'cm per snapshot interval'
set xlabel '{/Symbol g}_n (decreasing)'
set ylabel 'y (cm)'
set title 'u_x at x = 22.5 (and mirrored)'
set cbrange [-0.863049:0.863049]
set label 'S: absent' at graph 0.02, graph 0.95 tc rgb 'red' front
set label 'P_{cw}: absent' at graph 0.02, graph 0.88 tc rgb 'blue' front
plot 'fig2_ux_surface.dat' using (sqrt($1*$2)):(($3+$4)/2):1:2:3:4:5 with boxxyerror fs solid 1.0 noborder lc palette, 'fig2_surface.dat' using 1:2 with linespoints pt 7 ps 0.4 lc rgb 'orange'
unset arrow
unset label
unset object
set title 'u_y at x = 7.5 (and mirrored)'
set cbrange [-1.609741:1.609741]
set label 'D_{ho}: undetermined' at graph 0.02, graph 0.95 tc rgb 'red' front
set label 'P_{ccw}: absent' at graph 0.02, graph 0.88 tc rgb 'blue' front
plot 'fig2_uy_bulk.dat' using (sqrt($1*$2)):(($3+$4)/2):1:2:3:4:5 with boxxyerror fs solid 1.0 noborder lc palette, 'fig2_surface.dat' using 1:3 with linespoints pt 7 ps 0.4 lc rgb 'orange'
unset multiplot
