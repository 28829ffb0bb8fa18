# bad: linspace needs [first, last, count] (line 6)
name: bad
scene: ../scenes/small.yaml
seed: 1
vary:
  material.gamma_n: {linspace: [100, 200]}
