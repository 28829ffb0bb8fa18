# Confirmation of the Fig. 2 calibration (issue 26 part 5; docs/calibration.md, "The Fig. 2
# calibration"): the least implausible point the emulators found after wave 3 of
# sweeps/calibrate-fig2.yaml (its waves/best.csv, level cundall_strack, kind emulated:
# implausibility 0.548, by target S=0@2000 0.548, W=0@200 0.166, W@10000 0.389, surface@10000
# 0.297), never run by the calibration, rerun as a damping study with the paper's full
# averaging: 6 seeds x 200 averaged cycles after 50 transient ones, 10 gamma_n log-spaced over
# [50, 2e4] (both of the paper's transitions, 2000 and 200, inside by a factor 2.5 or more).
# `study analyze` locates gamma_1 and gamma_2 by every reading (docs/analysis.md,
# "Transitions") with intervals, and the W and S crossings the calibration's targets read.
#
# The point (calibrate-fig2's factors as run; the coupled factors' scene keys as the
# calibration sets them: wall radii [0.6, 1.4] x wall_size, drive.amplitude = 4 x^2 and
# drive.frequency = 10 / x for drive_speed x, 12 significant digits):
#   grains.count 1439, container.width 108.14763, material.tangential cundall_strack,
#   material.mu 0.56246621, container.material.mu 0.37365693, material.gamma_s 297.95939,
#   wall_size 1.0558339, drive_speed 0.72083212.
name: calibrate-fig2-confirm
scene: ../scenes/paper.yaml
seed: 2602
replicas: 6
output: results/calibrate-fig2-confirm
set:
  guard.max_overlap_fraction: 2.0 # as sweeps/calibrate-fig2.yaml
  grains.count: 1439
  container.width: 108.14763
  material.tangential: cundall_strack
  material.mu: 0.56246621
  container.material.mu: 0.37365693
  material.gamma_s: 297.95939
  container.wall_radii.min: 0.63350034
  container.wall_radii.max: 1.47816746
  drive.amplitude: 2.07839578089
  drive.frequency: 13.8728557212
vary:
  material.gamma_n: {logspace: [50, 20000, 10]}
