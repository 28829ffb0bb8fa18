# The transition check that CI runs (issue 13, part 5; ctest transitions.ci_wall_flow): the CI
# system (scenes/ci.yaml: 380 grains, the paper's Gamma = 16) in a 44 cm box instead of 40, so
# the bed is 0.9 of the box width deep. There two regime boundaries of the damping axis lie inside
# the sweep: grains move down the walls (the paper's bulk rolls) at gamma_n = 1e4 and up them at
# 500, and a surface cell of the closed stream function appears (the paper's gamma_1, by the
# flow's topology) as gamma_n falls (docs/results.md, "The CI checks").
# 8 gamma_n log-spaced over [500, 1e4], 6 seeds, 20 + 300 cycles (the reference's averaging, other
# seeds): 48 runs, about two minutes on two cores. gamma_1 rests on the fraction of runs with a
# surface cell, decided per grid value by a sign test that needs 6 agreeing seeds: at 200 cycles
# 4-5 of the 6 runs near the crossing and at 1e4 are decided, so gamma_1 reads "undetermined"; with
# 3 seeds the wall flow at 1e4 (W = -0.025) is not significant at t(2). `study analyze` must
# locate both inside the bands of tests/study/ci_wall_flow.yaml, derived from
# sweeps/ci-wall-flow-reference.yaml.
name: ci-wall-flow
scene: ../scenes/ci.yaml
seed: 2029
replicas: 6
output: results/ci-wall-flow
set:
  container.width: 44
  schedule.averaged_cycles: 300
vary:
  material.gamma_n: {logspace: [500, 10000, 8]}
