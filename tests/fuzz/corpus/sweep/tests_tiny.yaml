# Study runner tests: 3 gamma_n points x 2 replicas on a tiny scene, about 0.3 s a run.
name: tiny
scene: ../scenes/small.yaml
seed: 42
replicas: 2
vary:
  material.gamma_n: {logspace: [100, 10000, 3]}
