# Checkpoint/resume test (tests/study/checkpoint_resume.sh): 2 gamma_n points x 2 replicas on the
# tiny scene with 2 + 4 cycles and a checkpoint after every cycle.
name: checkpoint
scene: tiny_scene.yaml
seed: 7
replicas: 2
set:
  schedule.transient_cycles: 2
  schedule.averaged_cycles: 4
  schedule.checkpoint_every: 1
vary:
  material.gamma_n: {values: [300, 3000]}
