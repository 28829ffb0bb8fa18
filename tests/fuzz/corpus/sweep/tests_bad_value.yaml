# bad: an axis value the scene rejects (line 6)
name: bad
scene: ../scenes/small.yaml
seed: 1
vary:
  material.gamma_n: [100, -3]
