# bad: two values that are the same number give the same run
name: bad
scene: ../scenes/small.yaml
seed: 1
vary:
  material.gamma_n: [1000, 1e3]
