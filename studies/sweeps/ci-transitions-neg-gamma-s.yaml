# Negative control: gamma_s x 10.
# A negative control of the CI transition check (tests/study/ci_transitions.sh, ctest
# transitions.ci): the CI system (scenes/ci.yaml) with ten times the Haff-Werner damping
# (material.gamma_s = 1e4, walls likewise) at its own dt = 3e-5 s, where the slip relaxation rate
# (1 + 1/kappa) gamma_s x 4 contacts = 1.46e5 /s is 4.4x beyond Verlet's damping limit: the energy
# guard stops every run in its first cycles, so the CI study fails. One gamma_n and its 3 seeds,
# ~10 s on two cores.
name: ci-transitions-neg-gamma-s
scene: ../scenes/ci.yaml
seed: 503
replicas: 3
output: results/ci-transitions-neg-gamma-s
set:
  material.gamma_s: 1.0e4
vary:
  material.gamma_n: [2848.035868435802]
