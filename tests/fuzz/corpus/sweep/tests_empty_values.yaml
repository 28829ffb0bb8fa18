# bad: an axis without values (line 6)
name: bad
scene: ../scenes/small.yaml
seed: 1
vary:
  material.gamma_n: {values: []}
