# bad: the scene is a folder, not a readable file (line 3)
name: bad
scene: ../scenes/small.yaml
seed: 1
