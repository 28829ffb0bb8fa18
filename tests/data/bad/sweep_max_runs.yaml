# Bad input (tests/cli/sweep_inputs.cmake): a refinement budget above the limit on a sweep's runs.
name: bad-max-runs
scene: ../sweeps/tiny_scene.yaml
seed: 1
vary:
  material.gamma_n: {logspace: [100, 10000, 5]}
refine:
  axis: material.gamma_n
  response: W
  width: 0.2
  max_runs: 1e9
