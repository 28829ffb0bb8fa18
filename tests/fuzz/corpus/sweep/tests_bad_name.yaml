# bad: a name that cannot be a folder name (line 2)
name: my sweep/1
scene: ../scenes/small.yaml
seed: 1
