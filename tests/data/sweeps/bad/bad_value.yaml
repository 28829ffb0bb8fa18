# bad: an axis value the scene rejects (line 6)
name: bad
scene: ../tiny_scene.yaml
seed: 1
vary:
  material.gamma_n: [100, -3]
