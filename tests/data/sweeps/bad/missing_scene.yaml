# bad: the scene file does not exist (line 3)
name: bad
scene: ../no_such_scene.yaml
seed: 1
