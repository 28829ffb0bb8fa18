# Fig. 2-like: seed-mean displacement (cm per snapshot interval) vs height and decreasing gamma_n; white = positive (right/up), black = negative; orange: column surface; lines: transitions (red dashed: columns, blue dotted: pattern; bar at the top: total interval)
# grainshake analysis (git 3b6364d72d9c-dirty, 2026-12-25T15:41:33Z) of results/calibrate-fig2-confirm2
# method: binning
# options: cell=stored; columns.bulk_x=7.7179249; columns.surface_x=23.1537747; columns.width=2; bottom=6; surface.band=4; surface.fraction=0.5; significance=2; bootstrap.count=1000; bootstrap.seed=1; kernel.type=binning; kernel.width=auto; kernel.cutoff=auto; pattern.threshold=0.2; pattern.min_cells=3; pattern.significance=3; figures=true; particles.colour=radius; particles.run=auto; fig1.base=10000; fig1.count=9; fig1.min_phi=0.5; units=interval; kind=damping; collisions=(none); responses=default; gsa.method=from the blocks; gsa.confidence=0.95; gsa.levels=sweep; classes.bins=4; classes.rank_by=auto
# Re-run in this folder with: gnuplot fig2_map.gp
set terminal pngcairo size 1200,560 enhanced font 'Sans,10'
set output 'fig2_map.png'
set multiplot layout 1,2
set logscale x
set xrange [25000:40]
set yrange [0:69.80893]
set palette defined (0 'black', 0.5 'grey50', 1 'white')
unset key
set xtics ('20000' 20000, '10278' 10278.09, '5282' 5281.952, '2714' 2714.418, '1395' 1394.951, '717' 716.8712, '368' 368.4031, '189' 189.324, '97.3' 97.29439, '50' 50) rotate by 45 right
set mxtics 1
set bmargin 5
set lmargin 11
set rmargin 5
set cblabel 'cm per snapshot interval'
set xlabel '{/Symbol g}_n (decreasing)'
set ylabel 'y (cm)'
set title 'u_x at x = 23.15377 (and mirrored)'
set cbrange [-0.665581:0.665581]
set label 'S: undetermined' at graph 0.02, graph 0.95 tc rgb 'red' front
set label 'P_{cw}: absent' at graph 0.02, graph 0.88 tc rgb 'blue' front
plot 'fig2_ux_surface.dat' using (sqrt($1*$2)):(($3+$4)/2):1:2:3:4:5 with boxxyerror fs solid 1.0 noborder lc palette, 'fig2_surface.dat' using 1:2 with linespoints pt 7 ps 0.4 lc rgb 'orange'
unset arrow
unset label
unset object
set title 'u_y at x = 7.717925 (and mirrored)'
set cbrange [-2.272156:2.272156]
set label 'D_{ho}: undetermined' at graph 0.02, graph 0.95 tc rgb 'red' front
set label 'P_{ccw}: absent' at graph 0.02, graph 0.88 tc rgb 'blue' front
plot 'fig2_uy_bulk.dat' using (sqrt($1*$2)):(($3+$4)/2):1:2:3:4:5 with boxxyerror fs solid 1.0 noborder lc palette, 'fig2_surface.dat' using 1:3 with linespoints pt 7 ps 0.4 lc rgb 'orange'
unset multiplot
