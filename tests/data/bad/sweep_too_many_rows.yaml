# Bad input (tests/cli/sweep_inputs.cmake): 10^6 replicas x 10^6 sample points (was std::bad_alloc).
name: bad-too-many-rows
scene: ../sweeps/tiny_scene.yaml
seed: 1
replicas: 1000000
sample:
  method: sobol
  count: 1000000
  factors:
    material.mu: {uniform: [0.1, 0.5]}
