# The paper's Fig. 2 study on the variant that comes closest to the paper (issue 6, part 2): the
# stated model in a 75 cm wide box instead of 100 cm, the same 1000 grains, so the bed surface is
# near the paper's y ~ 60 (65 cm) instead of 44. In the sensitivity study (sweeps/sensitivity.yaml)
# it is the one variant with the paper's high-damping pattern, grains moving down along the
# walls at gamma_n = 1e4 ("bulk rolls"). Same grid as sweeps/damping.yaml: 30 gamma_n log-spaced
# over [50, 1e4], 50 + 200 cycles, with 6 seeds (180 runs; the first 3 replicas are the 90 runs
# of the 3-seed study, kept by id) so that the transitions, which rest on seed fractions and seed
# scatter, are decided with 5 degrees of freedom. `study analyze results/damping-narrow` locates
# the transitions (docs/results.md).
name: damping-narrow
scene: ../scenes/paper.yaml
seed: 2005
replicas: 6
output: results/damping-narrow
set:
  container.width: 75
  guard.max_overlap_fraction: 2.0 # as sweeps/damping.yaml
vary:
  material.gamma_n: {logspace: [50, 10000, 30]}
