# Locating the wall-flow reversal of the 75 cm box (sweeps/damping-narrow.yaml: 1000 grains, the
# stated model; the wall column's u_y changes sign between gamma_n ~ 775 and 1160 there) by
# refinement instead of the uniform 30 x 3 grid (issue 14, docs/performance.md "Refinement
# against the uniform grid"). Round 0 is the 4-point grid over [50, 1e4] (spacing 1.766 in
# ln gamma_n); each round bisects the brackets where the sign of the seed mean of W (the wall
# flow of `study analyze`'s wall_flow transition) differs between neighbours, until every such
# bracket is at most 0.2 wide in ln gamma_n (4 rounds for one sign change: 1.766 / 2^4 = 0.110,
# a half-spacing of 0.055); then the bracket ends whose sign the analysis's t-test leaves
# undetermined are topped up from 3 to 6 replicas (3 runs each): 12 + 4 x 3 = 24 runs, 30 with
# both ends topped up, within max_runs 30 (one third of the uniform grid's 90 runs; with 5
# replicas, 28 runs, the interval's upper side is 0.106: results/refine-narrow). Same seed,
# scene and schedule as damping-narrow (50 + 200 cycles), so a point both grids share (50 and
# 1e4) is the same run, and a refined run has the seed and id it has in any grid containing it.
name: refine-narrow
scene: ../scenes/paper.yaml
seed: 2005
replicas: 3
output: results/refine-narrow
set:
  container.width: 75
  guard.max_overlap_fraction: 2.0 # as sweeps/damping-narrow.yaml
vary:
  material.gamma_n: {logspace: [50, 10000, 4]}
refine:
  axis: material.gamma_n
  response: W
  width: 0.2
  max_runs: 30
  replicas: 6
