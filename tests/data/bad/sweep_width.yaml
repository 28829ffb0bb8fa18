# Bad input (tests/cli/sweep_inputs.cmake): a refine width far below what the axis resolves.
name: bad-width
scene: ../sweeps/tiny_scene.yaml
seed: 1
vary:
  material.gamma_n: {logspace: [100, 10000, 5]}
refine:
  axis: material.gamma_n
  response: W
  width: 1e-300
  max_runs: 40
