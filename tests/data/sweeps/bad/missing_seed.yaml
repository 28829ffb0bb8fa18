# bad: no master seed
name: bad
scene: ../tiny_scene.yaml
