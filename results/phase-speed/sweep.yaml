# Phase map in (gamma_n, A 2 pi f / sqrt(L g)) at the paper's peak acceleration A (2 pi f)^2 =
# 16.1 g: the drive speed 251 s cm/s with amplitude 4 s^2 cm and frequency 10/s Hz, s from 0.5 to
# 2, in the 75 cm box (1000 grains, h/L = 0.86, the geometry with the paper's high-damping bulk
# rolls), at five gamma_n from 1e4 to 50, 3 seeds, 15 transient + 60 averaged cycles (as
# screen.yaml): 75 runs.
# It tests the paper's claim that the transitions depend only weakly on the shaking velocity.
# `study analyze results/phase-speed` draws the regime map (docs/results.md, "Phase maps").
name: phase-speed
scene: ../scenes/paper.yaml
seed: 8102
replicas: 3
output: results/phase-speed
set:
  container.width: 75
  schedule.transient_cycles: 15
  schedule.averaged_cycles: 60
  guard.max_overlap_fraction: 2.0 # as sweeps/damping.yaml
vary:
  material.gamma_n: [1.0e4, 2000, 500, 200, 50]
zip:
  # s = 0.5, 0.71, 1, 1.41, 2: A 2 pi f / sqrt(L g) = 0.93 s in the 75 cm box.
  - drive.amplitude: [1, 2, 4, 8, 16]
    drive.frequency: [20, 14.1421356237, 10, 7.07106781187, 5]
analysis:
  kind: phase-map
  axes: [material.gamma_n, drive.frequency]
