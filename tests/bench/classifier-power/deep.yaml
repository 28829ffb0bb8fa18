# Power study of the per-run topology classifier (tests/bench/classifier_power.sh): a deep bed,
# 1000 grains in a 60 cm box (h/L ~ 1.1), at gamma_n = 1e4, whose wall flow is strongly down
# (one bulk roll per half). Single runs of 60 averaged cycles (6 blocks of 10 cycles), as the
# screens' runs; seeds differ only in the grains' initial placement.
name: power-deep
scene: ../../../studies/scenes/paper.yaml
seed: 9101
replicas: 16
set:
  container.width: 60
  schedule.transient_cycles: 30
  schedule.averaged_cycles: 60
  guard.max_overlap_fraction: 2.0 # as studies/sweeps/damping.yaml
vary:
  material.gamma_n: [1.0e4]
