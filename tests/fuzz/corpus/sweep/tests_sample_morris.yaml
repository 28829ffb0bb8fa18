# Study runner tests: a Morris screening of three factors (3 trajectories of 4 points) crossed
# with two gamma_n values on the tiny scene.
name: sample_morris
scene: ../scenes/small.yaml
seed: 42
vary:
  material.gamma_n: [1000, 100]
sample:
  method: morris
  count: 3
  levels: 4
  factors:
    material.mu: {uniform: [0.2, 0.8]}
    material.gamma_s: {loguniform: [100, 3000]}
    material.tangential: {choice: [haff_werner, cundall_strack]}
