# Bad input (tests/cli/sweep_inputs.cmake): a sample count of 0.
name: bad-count-zero
scene: ../sweeps/tiny_scene.yaml
seed: 1
sample:
  method: sobol
  count: 0
  factors:
    material.mu: {uniform: [0.1, 0.5]}
