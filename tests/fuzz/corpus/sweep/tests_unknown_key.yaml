# bad: an unknown top-level key (line 5)
name: bad
scene: ../scenes/small.yaml
seed: 1
replica: 2
