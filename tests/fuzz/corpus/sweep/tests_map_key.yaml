# bad: the axis key names a map of the scene (line 6)
name: bad
scene: ../scenes/small.yaml
seed: 1
vary:
  material: [100, 200]
