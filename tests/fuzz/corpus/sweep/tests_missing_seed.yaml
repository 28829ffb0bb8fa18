# bad: no master seed
name: bad
scene: ../scenes/small.yaml
