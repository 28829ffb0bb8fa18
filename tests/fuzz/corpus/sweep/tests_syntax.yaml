# bad: a YAML syntax error (an unclosed flow sequence)
name: bad
scene: ../scenes/small.yaml
seed: 1
vary:
  material.gamma_n: [100, 200
