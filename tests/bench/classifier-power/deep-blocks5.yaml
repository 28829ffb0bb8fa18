# The deep bed of deep.yaml with the 60 averaged cycles stored in 12 blocks of 5 cycles: does a
# shorter block (more dof for the block error) give the classifier its power? A deep bed,
# 1000 grains in a 60 cm box (h/L ~ 1.1), at gamma_n = 1e4, whose wall flow is strongly down
# (one bulk roll per half). Single runs of 60 averaged cycles; seeds differ only in the grains'
# initial placement.
name: power-deep-blocks5
scene: ../../../studies/scenes/paper.yaml
seed: 9103
replicas: 8
set:
  container.width: 60
  schedule.transient_cycles: 30
  schedule.averaged_cycles: 60
  output.block_cycles: 5 # 12 blocks of 5 cycles (11 dof) instead of 6 of 10
  guard.max_overlap_fraction: 2.0 # as studies/sweeps/damping.yaml
vary:
  material.gamma_n: [1.0e4]
