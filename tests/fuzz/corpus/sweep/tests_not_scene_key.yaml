# bad: the axis key is not a scene key (line 6)
name: bad
scene: ../scenes/small.yaml
seed: 1
vary:
  material.gama_n: [100, 200]
