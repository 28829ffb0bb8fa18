# bad: logspace endpoints must be > 0 (line 6)
name: bad
scene: ../scenes/small.yaml
seed: 1
vary:
  material.gamma_n: {logspace: [0, 1000, 3]}
