# Power study of the per-run topology classifier (results/classifier-power/summary.md, "Power against averaging"): a deep bed,
# 1000 grains in a 60 cm box (h/L ~ 1.1), at gamma_n = 1e4, whose wall flow is strongly down
# (one bulk roll per half). Single runs of 180 averaged cycles (18 blocks of 10 cycles), three times the
# screens' averaging, to measure how the power grows with it; seeds differ only in the grains' initial placement.
name: power-deep-long
scene: ../../../studies/scenes/paper.yaml
seed: 9101
replicas: 8
set:
  container.width: 60
  schedule.transient_cycles: 30
  schedule.averaged_cycles: 180
  guard.max_overlap_fraction: 2.0 # as studies/sweeps/damping.yaml
vary:
  material.gamma_n: [1.0e4]
