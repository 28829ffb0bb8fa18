# bad: an unknown top-level key (line 5)
name: bad
scene: ../tiny_scene.yaml
seed: 1
replica: 2
