# bad: the same key in vary and in a zip group (line 8, first on line 6)
name: bad
scene: ../scenes/small.yaml
seed: 1
vary:
  material.gamma_n: [100, 200]
zip:
  - material.gamma_n: [300, 400]
    material.mu: [0.1, 0.2]
