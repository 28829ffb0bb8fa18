# Reference for the CI wall-flow check (issue 13, part 5): the system of sweeps/ci-wall-flow.yaml
# (scenes/ci.yaml in a 44 cm box) over the same 8 gamma_n, with 6 seeds and 50 + 300 cycles
# (the same seeds' count and averaging, 2.5x the transient, other seeds). `study analyze results/ci-wall-flow-reference`
# locates the wall-flow reversal; the bands of tests/study/ci_wall_flow.yaml are derived from it
# by `check_transitions derive` (docs/results.md, "The CI checks"). 48 runs, about 8 min on two
# cores.
name: ci-wall-flow-reference
scene: ../scenes/ci.yaml
seed: 4343
replicas: 6
output: results/ci-wall-flow-reference
set:
  container.width: 44
  schedule.transient_cycles: 50
  schedule.averaged_cycles: 300
vary:
  material.gamma_n: {logspace: [500, 10000, 8]}
