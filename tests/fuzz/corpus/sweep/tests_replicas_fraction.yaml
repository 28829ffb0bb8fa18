# bad: non-integral replicas (line 5)
name: bad
scene: ../scenes/small.yaml
seed: 1
replicas: 1.5
