# bad: an unknown axis form (line 6)
name: bad
scene: ../scenes/small.yaml
seed: 1
vary:
  material.gamma_n: {range: [100, 200]}
