# Second confirmation of the Fig. 2 calibration (issue 26 part 5; docs/calibration.md, "The Fig. 2
# calibration"): the least implausible *measured* point after wave 5 of
# sweeps/calibrate-fig2.yaml (its waves/best.csv, level haff_werner_paper_slip, kind run:
# implausibility 2.514, by target S=0@2000 2.39, W=0@200 2.51, W@10000 1.46, surface@10000 1.39;
# a design point of wave 5, measured there with 2 seeds x 100 cycles), rerun as a damping study
# with the paper's full averaging: 6 seeds x 200 averaged cycles after 50 transient ones, 10 gamma_n
# log-spaced over [50, 2e4], as sweeps/calibrate-fig2-confirm.yaml.
#
# The point (calibrate-fig2's factors as run; coupled keys as the calibration sets them):
#   grains.count 1010, container.width 77.179249, material.tangential haff_werner_paper_slip,
#   material.mu 0.64709078, container.material.mu 0.021203813, material.gamma_s 835.86853,
#   wall_size 0.90150213, drive_speed 1.1067153.
name: calibrate-fig2-confirm2
scene: ../scenes/paper.yaml
seed: 2603
replicas: 6
output: results/calibrate-fig2-confirm2
set:
  guard.max_overlap_fraction: 2.0 # as sweeps/calibrate-fig2.yaml
  grains.count: 1010
  container.width: 77.179249
  material.tangential: haff_werner_paper_slip
  material.mu: 0.64709078
  container.material.mu: 0.021203813
  material.gamma_s: 835.86853
  container.wall_radii.min: 0.540901278
  container.wall_radii.max: 1.262102982
  drive.amplitude: 4.89927502102
  drive.frequency: 9.03574749531
vary:
  material.gamma_n: {logspace: [50, 20000, 10]}
