# The transition check that CI runs (issue 6, part 4; ctest label `transitions`): the CI system
# (scenes/ci.yaml: 380 grains in a 40 cm box, the paper's Gamma = 16 and A 2 pi f / sqrt(L g) =
# 0.80) at 12 gamma_n log-spaced over [100, 1e4], 3 seeds, 20 + 100 cycles: 36 runs, about 3 min
# on two cores. `study analyze results/ci-transitions` must find the bulk rolls vanishing inside
# the band of tests/study/ci_transitions.yaml and no surface-roll transition (the model's own
# regimes; docs/results.md).
name: ci-transitions
scene: ../scenes/ci.yaml
seed: 2027
replicas: 3
output: results/ci-transitions
vary:
  material.gamma_n: {logspace: [100, 10000, 12]}
