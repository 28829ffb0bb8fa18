# bad: a non-integral point count (line 6)
name: bad
scene: ../scenes/small.yaml
seed: 1
vary:
  material.gamma_n: {linspace: [100, 200, 2.5]}
