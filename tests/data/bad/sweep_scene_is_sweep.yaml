# Bad input (tests/cli/sweep_inputs.cmake): the base scene named here is itself a sweep.
name: bad-scene-is-sweep
scene: ../sweeps/tiny.yaml
seed: 1
