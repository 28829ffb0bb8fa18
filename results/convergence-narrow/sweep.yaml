# The convergence study of the 75 cm box's transitions (issue 25): the scene of
# sweeps/damping-narrow.yaml (1000 grains, 75 cm box, h/L ~ 0.8) with 12 seeds and 400 averaged
# cycles on a reduced gamma_n grid of 12 values log-spaced over [50, 4e4], reaching above the
# paper's range because the seed-pooled flow of damping-narrow already has a surface cell at 1e4.
# The run files keep their block means (10 cycles a block), so the analysis reads 100, 200 and
# 400 averaged cycles from the same runs (the first 10, 20, 40 blocks are exactly the shorter
# runs: the observers do not act on the dynamics) and 3, 6, 12 seeds as replica subsets.
name: convergence-narrow
scene: ../scenes/paper.yaml
seed: 2005
replicas: 12
output: results/convergence-narrow
set:
  container.width: 75
  guard.max_overlap_fraction: 2.0 # as sweeps/damping-narrow.yaml
  schedule.averaged_cycles: 400
vary:
  material.gamma_n: {logspace: [50, 40000, 12]}
