# bad: an empty vary map (line 5)
name: bad
scene: ../tiny_scene.yaml
seed: 1
vary: {}
