# Fig. 2-like: seed-mean displacement per snapshot interval vs height and decreasing gamma_n; white = positive (right/up), black = negative; lines: transitions (dashed: columns, dotted: pattern; shaded: total interval)
# grainshake analysis (git 32644f682a84, 2026-12-18T07:52:00Z) of results/ci-transitions-reference
# method: binning
# options: cell=stored; columns.bulk_x=4; columns.surface_x=12; columns.width=2; bottom=6; surface.band=4; surface.fraction=0.5; significance=2; bootstrap.count=1000; bootstrap.seed=1; kernel.type=binning; kernel.width=1; kernel.cutoff=3; pattern.threshold=0.2; pattern.min_cells=3; pattern.significance=3; figures=true; particles.colour=radius; particles.run=auto; fig1.base=10000; fig1.count=9; kind=damping; collisions=(none); responses=default; gsa.method=from the blocks; gsa.confidence=0.95; gsa.levels=sweep; classes.bins=4; classes.rank_by=auto
# Re-run in this folder with: gnuplot fig2_map.gp
set terminal pngcairo size 1200,560 enhanced font 'Sans,10'
set output 'fig2_map.png'
set multiplot layout 1,2
set logscale x
set xrange [12500:80]
set yrange [0:50.70524]
set palette defined (0 'black', 0.5 'grey50', 1 'white')
unset key
set xlabel '{/Symbol g}_n (decreasing)'
set ylabel 'y (cm)'
set title 'u_x at x = 12 (and mirrored)'
set cbrange [-0.1736606:0.1736606]
set label 'S: absent' at graph 0.02, graph 0.95 tc rgb 'red' front
set object 1 rect from 6860.624, graph 0 to 11185.44, graph 1 front fc rgb 'blue' fs transparent solid 0.12 noborder
set arrow from 8697.49, graph 0 to 8697.49, graph 1 nohead lc rgb 'blue' lw 2 dt 3 front
set label 'P_{cw}: 8697' at 8697.49, graph 0.9 offset 0.5,0 tc rgb 'blue' front
plot 'fig2_ux_surface.dat' using (sqrt($1*$2)):(($3+$4)/2):1:2:3:4:5 with boxxyerror fs solid 1.0 noborder lc palette, 'fig2_surface.dat' using 1:2 with linespoints pt 7 ps 0.4 lc rgb 'orange'
unset arrow
unset label
unset object
set title 'u_y at x = 4 (and mirrored)'
set cbrange [-0.4320137:0.4320137]
set label 'D: absent' at graph 0.02, graph 0.95 tc rgb 'red' front
set label 'P_{ccw}: absent' at graph 0.02, graph 0.9 tc rgb 'blue' front
plot 'fig2_uy_bulk.dat' using (sqrt($1*$2)):(($3+$4)/2):1:2:3:4:5 with boxxyerror fs solid 1.0 noborder lc palette, 'fig2_surface.dat' using 1:3 with linespoints pt 7 ps 0.4 lc rgb 'orange'
unset multiplot
