# Locating the wall-flow reversal of the 75 cm box (sweeps/damping-narrow.yaml: 1000 grains, the
# stated model; the wall column's u_y changes sign between gamma_n ~ 775 and 930 there) by
# refinement instead of the uniform 30 x 3 grid (issue 14, docs/performance.md "Refinement
# against the uniform grid"). Round 0 is the 5-point grid over [50, 1e4] (spacing 1.32 in
# ln gamma_n); each round bisects the brackets where the sign of the seed mean of W (the wall
# flow of `study analyze`'s wall_flow transition) differs between neighbours, until every such
# bracket is at most 0.2 wide in ln gamma_n (3 rounds for one sign change: 1.32 / 2^3 = 0.166),
# within 27 runs (0.3 of the uniform grid's 90). Same seed, scene and schedule as damping-narrow
# (50 + 200 cycles, 3 replicas), so a point both grids share is the same run.
name: refine-narrow
scene: ../scenes/paper.yaml
seed: 2005
replicas: 3
output: results/refine-narrow
set:
  container.width: 75
  guard.max_overlap_fraction: 2.0 # as sweeps/damping-narrow.yaml
vary:
  material.gamma_n: {logspace: [50, 10000, 5]}
refine:
  axis: material.gamma_n
  response: W
  width: 0.2
  max_runs: 27
