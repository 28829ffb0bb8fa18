# bad: the base scene itself is invalid (its own file and line are reported)
name: bad
scene: ../../bad/bad_gamma.yaml
seed: 1
