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
    # Haff-Werner, the Cundall-Strack spring, and the printed torques with the dissipative slip
    # (docs/model.md §1.4, §1.4b, §1.4c).
    material.tangential: {choice: [haff_werner, cundall_strack, haff_werner_paper_slip]}
    material.mu: {uniform: [0.2, 0.8]}
    container.material.mu: {uniform: [0.0, 1.0]} # the wall particles' Coulomb coefficient
    # Up to 1500 /s: the largest damping rate is about 15 gamma_s here, and velocity Verlet at
    # the paper scene's dt = 3e-5 s needs rate x dt < 1 (gamma_s < 2200; at 1e4 the runs stop
    # on the energy guard).
    material.gamma_s: {loguniform: [100, 1500]}
    # Wall-particle radii [0.6, 1.4] cm scaled by s: fine (s = 0.5) to coarse (s = 1.6).
    wall_size:
      loguniform: [0.5, 1.6]
      set:
        container.wall_radii.min: {times: 0.6}
        container.wall_radii.max: {times: 1.4}
    # Bed depth through the number of grains (the paper's 1000: a bed about 40 cm deep).
    grains.count: {integer: [700, 1300]}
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
