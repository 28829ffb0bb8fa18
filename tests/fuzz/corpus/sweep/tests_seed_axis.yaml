# bad: the seed is not an axis (line 6)
name: bad
scene: ../scenes/small.yaml
seed: 1
vary:
  seed: [1, 2]
