# bad: the base scene itself is invalid (its own file and line are reported)
name: bad
scene: ../scenes/small.yaml
seed: 1
