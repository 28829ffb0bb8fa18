# Phase map in (gamma_n, h/L): the stated model with the paper's 1000 grains in boxes 55 to 120 cm
# wide, so the bed depth over the box width h/L runs from about 1.5 to 0.3 (the paper's box: 0.44;
# the 75 cm box of damping-narrow.yaml: 0.86), at five gamma_n from 1e4 to 50 and the paper's
# drive (A = 4 cm, f = 10 Hz, 16.1 g), 3 seeds, 15 transient + 60 averaged cycles (as
# screen.yaml): 90 runs.
# `study analyze results/phase-depth` draws the regime map with its boundaries (docs/results.md,
# "Phase maps").
name: phase-depth
scene: ../scenes/paper.yaml
seed: 8101
replicas: 3
output: results/phase-depth
set:
  schedule.transient_cycles: 15
  schedule.averaged_cycles: 60
  output.field_height: 130 # the deepest bed (55 cm box) reaches about 80 cm
  guard.max_overlap_fraction: 2.0 # as sweeps/damping.yaml
vary:
  container.width: [55, 65, 75, 87, 100, 120]
  material.gamma_n: [1.0e4, 2000, 500, 200, 50]
analysis:
  kind: phase-map
  axes: [material.gamma_n, container.width]
