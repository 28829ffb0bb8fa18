# bad: a zip group of unequal lengths (line 6)
name: bad
scene: ../scenes/small.yaml
seed: 1
zip:
  - material.gamma_n: [100, 200, 300]
    material.mu: [0.1, 0.2]
