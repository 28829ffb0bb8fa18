# one run's grains at the end of the run, coloured by radius (cm); grey: wall particles
# grainshake analysis (git 3b6364d72d9c-dirty, 2026-12-25T15:41:33Z) of results/calibrate-fig2-confirm2
# method: binning
# options: cell=stored; columns.bulk_x=7.7179249; columns.surface_x=23.1537747; columns.width=2; bottom=6; surface.band=4; surface.fraction=0.5; significance=2; bootstrap.count=1000; bootstrap.seed=1; kernel.type=binning; kernel.width=auto; kernel.cutoff=auto; pattern.threshold=0.2; pattern.min_cells=3; pattern.significance=3; figures=true; particles.colour=radius; particles.run=auto; fig1.base=10000; fig1.count=9; fig1.min_phi=0.5; units=interval; kind=damping; collisions=(none); responses=default; gsa.method=from the blocks; gsa.confidence=0.95; gsa.levels=sweep; classes.bins=4; classes.rank_by=auto
# Re-run in this folder with: gnuplot fig_particles.gp
set terminal pngcairo size 900,1339 enhanced font 'Sans,10'
set output 'fig_particles.png'
set size ratio -1
unset key
set xrange [-2:79.17925]
set yrange [-2:125.7689]
set xlabel 'x (cm)'
set ylabel 'y (cm)'
set palette rgb 33,13,10
set cblabel 'radius (cm)'
set title sprintf('run %s: {/Symbol g}_n = %g, seed %d', 'ec1bb33789a2eb18', 1394.951, 28956640468843100)
plot 'fig_walls.dat' using 1:2:3 with circles fc rgb 'grey70' fs solid noborder, 'fig_particles.dat' using 1:2:3:3 with circles lc palette fs solid 0.9 border lc rgb 'grey30'
