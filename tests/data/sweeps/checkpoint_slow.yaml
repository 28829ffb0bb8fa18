# Checkpoint/resume test (tests/study/checkpoint_resume.sh, steps 2 and 3, and tests/study/mpi_checkpoint.sh): 2 gamma_n points x 2 replicas on the
# tiny scene with 2 + 40 cycles and a checkpoint after every cycle: long enough (about 1.5 s a run) that
# a run seen with a checkpoint is still running when the test SIGKILLs it (with 2 + 4 cycles, 0.2 s
# a run, a run could finish and remove its checkpoint in between).
name: checkpoint-slow
scene: tiny_scene.yaml
seed: 7
replicas: 2
set:
  schedule.transient_cycles: 2
  schedule.averaged_cycles: 40
  schedule.checkpoint_every: 1
vary:
  material.gamma_n: {values: [300, 3000]}
