# Reference for the CI transition check (issue 6, part 4): the CI system (scenes/ci.yaml, 380
# grains in a 40 cm box at the paper's Gamma = 16 and A 2 pi f / sqrt(L g) = 0.80) over the same
# 12 gamma_n as sweeps/ci-transitions.yaml, with 6 seeds and 50 + 300 cycles (2.5x the transient,
# 3x the averaging). `study analyze results/ci-transitions-reference` locates the transitions; the
# acceptance bands of tests/study/ci_transitions.yaml are derived from it (docs/results.md).
# 72 runs, about 15 min on two cores.
name: ci-transitions-reference
scene: ../scenes/ci.yaml
seed: 4242
replicas: 6
output: results/ci-transitions-reference
set:
  schedule.transient_cycles: 50
  schedule.averaged_cycles: 300
vary:
  material.gamma_n: {logspace: [100, 10000, 12]}
