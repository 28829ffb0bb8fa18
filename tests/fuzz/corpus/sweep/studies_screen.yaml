# Which model details, and which combinations of them, decide the wall-flow direction and the
# roll pattern: a Morris screening (docs/studies.md, "Sampled designs") of the details the
# one-at-a-time study (sensitivity.yaml) varied, at gamma_n = 1e4, 2000 and 200, from the paper
# scene, 15 transient + 60 averaged cycles as sensitivity.yaml. 10 trajectories of 8 points over
# 7 factors at each gamma_n: 240 runs. `study analyze results/screen` writes the Morris indices
# (mu, mu*, sigma with bootstrap intervals) per gamma_n for the wall-column flow, S, D, the
# surface height and the regime (docs/analysis.md, "Global sensitivity"; docs/results.md).
name: screen
scene: ../scenes/paper.yaml
seed: 7001
output: results/screen
set:
  schedule.transient_cycles: 15
  schedule.averaged_cycles: 60
  guard.max_overlap_fraction: 2.0 # as sweeps/damping.yaml
vary:
  material.gamma_n: [1.0e4, 2000, 200]
sample:
  method: morris
  count: 10 # trajectories
  levels: 4
  factors:
    material.tangential: {choice: [haff_werner, cundall_strack]}
    material.mu: {uniform: [0.2, 0.8]}
    container.material.mu: {uniform: [0.0, 1.0]} # the wall particles' Coulomb coefficient
    material.gamma_s: {loguniform: [100, 10000]}
    # Wall-particle radii [0.6, 1.4] cm scaled by s: fine (s = 0.5) to coarse (s = 1.6).
    wall_size:
      loguniform: [0.5, 1.6]
      set:
        container.wall_radii.min: {times: 0.6}
        container.wall_radii.max: {times: 1.4}
    # Bed depth through the number of grains (1000: 0.45 of the paper's wall height).
    grains.count: {integer: [700, 1500]}
    # Drive speed A 2 pi f = 251 s cm/s at the paper's peak acceleration A (2 pi f)^2 = 16.1 g:
    # amplitude 4 s^2 cm, frequency 10 / s Hz.
    drive_speed:
      loguniform: [0.7, 1.4]
      set:
        drive.amplitude: {times: 4, power: 2}
        drive.frequency: {times: 10, power: -1}
analysis:
  kind: sensitivity-global
  responses: [uy_wall, S, D, surface, regime]
