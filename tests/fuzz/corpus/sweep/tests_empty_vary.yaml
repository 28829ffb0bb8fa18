# bad: an empty vary map (line 5)
name: bad
scene: ../scenes/small.yaml
seed: 1
vary: {}
