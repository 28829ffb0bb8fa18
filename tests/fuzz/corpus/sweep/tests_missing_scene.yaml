# bad: the scene file does not exist (line 3)
name: bad
scene: ../scenes/small.yaml
seed: 1
