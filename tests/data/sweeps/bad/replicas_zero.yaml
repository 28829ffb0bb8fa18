# bad: non-positive replicas (line 5)
name: bad
scene: ../tiny_scene.yaml
seed: 1
replicas: 0
