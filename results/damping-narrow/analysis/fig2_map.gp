# Fig. 2-like: seed-mean displacement per snapshot interval vs height and decreasing gamma_n; white = positive (right/up), black = negative; lines: transitions (dashed: columns, dotted: pattern; shaded: total interval)
# grainshake analysis (git d18c3dbab8e5-dirty, 2026-12-13T17:16:16Z) of results/damping-narrow
# method: binning
# options: cell=stored; columns.bulk_x=7.5; columns.surface_x=22.5; columns.width=2; bottom=6; surface.band=4; surface.fraction=0.5; significance=2; bootstrap.count=1000; bootstrap.seed=1; kernel.type=binning; kernel.width=1; kernel.cutoff=3; pattern.threshold=0.2; pattern.min_cells=3; pattern.significance=3; figures=true; particles.colour=radius; particles.run=auto; fig1.base=10000; fig1.count=9; kind=damping; collisions=(none)
# Re-run in this folder with: gnuplot fig2_map.gp
set terminal pngcairo size 1200,560 enhanced font 'Sans,10'
set output 'fig2_map.png'
set multiplot layout 1,2
set logscale x
set xrange [12500:40]
set yrange [0:69.50121]
set palette defined (0 'black', 0.5 'grey50', 1 'white')
unset key
set xlabel '{/Symbol g}_n (decreasing)'
set ylabel 'y (cm)'
set title 'u_x at x = 22.5 (and mirrored)'
set cbrange [-0.8587824:0.8587824]
set label 'S: absent' at graph 0.02, graph 0.95 tc rgb 'red' front
set label 'P_{cw}: absent' at graph 0.02, graph 0.9 tc rgb 'blue' front
plot 'fig2_ux_surface.dat' using (sqrt($1*$2)):(($3+$4)/2):1:2:3:4:5 with boxxyerror fs solid 1.0 noborder lc palette, 'fig2_surface.dat' using 1:2 with linespoints pt 7 ps 0.4 lc rgb 'orange'
unset arrow
unset label
unset object
set title 'u_y at x = 7.5 (and mirrored)'
set cbrange [-1.608378:1.608378]
set label 'D: absent' at graph 0.02, graph 0.95 tc rgb 'red' front
set label 'P_{ccw}: absent' at graph 0.02, graph 0.9 tc rgb 'blue' front
plot 'fig2_uy_bulk.dat' using (sqrt($1*$2)):(($3+$4)/2):1:2:3:4:5 with boxxyerror fs solid 1.0 noborder lc palette, 'fig2_surface.dat' using 1:3 with linespoints pt 7 ps 0.4 lc rgb 'orange'
unset multiplot
