# Negative control: gamma_n doubled.
# A negative control of the CI transition check (tests/study/ci_transitions.sh, ctest
# transitions.ci): the CI system (scenes/ci.yaml) with an engine whose normal damping is twice the
# scene's: the runs use 2 gamma_n (and 2 x the settling gamma_n) and are checked at gamma_n
# (--scale-gamma-n 0.5), at 2 of the 12 gamma_n of sweeps/ci-transitions.yaml and its 3 seeds x (20
# + 100) cycles; `check_transitions --values-only` must reject it against the bands of
# tests/study/ci_transitions.yaml. 6 runs, ~15 s on two cores.
name: ci-transitions-neg-gamma-n
scene: ../scenes/ci.yaml
seed: 501
replicas: 3
output: results/ci-transitions-neg-gamma-n
set:
  schedule.settle.gamma_n: 2.0e4
vary:
  material.gamma_n: [20000.0, 5696.071736871604]
