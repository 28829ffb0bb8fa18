# The wall-flow check that CI runs (issue 13, part 5; ctest transitions.ci_wall_flow): the CI
# system (scenes/ci.yaml: 380 grains, the paper's Gamma = 16) in a 44 cm box instead of 40, so
# the bed is 0.9 of the box width deep. There the model's one regime boundary of the damping
# axis lies inside the sweep: grains move down the walls (the paper's bulk rolls) at
# gamma_n = 1e4 and up them (the low-damping pattern) at 500 (docs/results.md, "The CI checks").
# 8 gamma_n log-spaced over [500, 1e4], 3 seeds, 20 + 100 cycles: 24 runs, about a minute on
# two cores. `study analyze` must locate the wall-flow reversal inside the band of
# tests/study/ci_wall_flow.yaml, derived from sweeps/ci-wall-flow-reference.yaml.
name: ci-wall-flow
scene: ../scenes/ci.yaml
seed: 2029
replicas: 3
output: results/ci-wall-flow
set:
  container.width: 44
vary:
  material.gamma_n: {logspace: [500, 10000, 8]}
