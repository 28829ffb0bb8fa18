# Negative control: mu_wall = 0.
# A negative control of the CI transition check (tests/study/ci_transitions.sh, ctest
# transitions.ci): the CI system (scenes/ci.yaml) with no friction at grain-wall contacts
# (container.material.mu = 0), at 2 of the 12 gamma_n of sweeps/ci-transitions.yaml and its 3 seeds
# x (20 + 100) cycles; `check_transitions --values-only` must reject it against the bands of
# tests/study/ci_transitions.yaml. 6 runs, ~15 s on two cores.
name: ci-transitions-neg-mu-wall
scene: ../scenes/ci.yaml
seed: 502
replicas: 3
output: results/ci-transitions-neg-mu-wall
set:
  container.material.mu: 0
vary:
  material.gamma_n: [10000.0, 2848.035868435802]
