# Bad input (tests/cli/sweep_inputs.cmake): `count` given twice inside `sample:`.
name: bad-sample-duplicate
scene: ../sweeps/tiny_scene.yaml
seed: 1
sample:
  method: sobol
  count: 8
  factors:
    material.mu: {uniform: [0.1, 0.5]}
  count: 16
