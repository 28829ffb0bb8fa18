# Power study of the per-run topology classifier (tests/bench/classifier_power.sh): a shallow bed,
# 600 grains in the 100 cm box (h/L ~ 0.26), at gamma_n = 50, whose grains rise along the walls.
# Single runs of 60 averaged cycles (6 blocks of 10 cycles), as the screens' runs.
name: power-shallow
scene: ../../../studies/scenes/paper.yaml
seed: 9102
replicas: 16
set:
  container.width: 100
  grains.count: 600
  schedule.transient_cycles: 30
  schedule.averaged_cycles: 60
  guard.max_overlap_fraction: 2.0 # as studies/sweeps/damping.yaml
vary:
  material.gamma_n: [50]
