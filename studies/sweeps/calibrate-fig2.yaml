# DRAFT, NOT YET RUN (issue 26 part 4): the calibration of the model's unstated details to the
# paper's Fig. 2 by history matching (docs/calibration.md, "The calibrate study kind"). Nothing in
# results/ comes from this file. The targets' values and errors below are first readings of the
# paper's text, to be argued before the run:
# - W at gamma_n = 1e4 < 0: grains slide down the walls at high damping (the wall flow, cm/s);
# - W at gamma_n = 200 ~ 0: the downward flow along the wall vanishes near gamma_2 ~ 200;
# - the free surface at y ~ 60 cm in the L = 100 box at gamma_n = 1e4.
# Not expressible yet, so left out: the grain count (an integer factor), the wall-particle size
# and the drive speed at 16 g (coupled factors of sweeps/search.yaml), the transitions gamma_1
# and gamma_2 themselves as targets (study-level, not per-run responses).
# Cost: wave 1 = 15 points x 3 levels x 2 gamma_n x 2 replicas = 180 runs, each later wave
# 8 x 3 x 2 x 2 = 96 runs (fewer once a level is ruled out). docs/studies.md's costs (damping.yaml
# ~19 CPU-s a run of 250 cycles on idle cores, search.yaml ~41 CPU-s a run of 75 cycles on shared
# ones) put a run of 15 + 100 cycles at 20-60 CPU-s: wave 1 about 1-3 CPU-hours, not measured.
name: calibrate-fig2
scene: ../scenes/paper.yaml
seed: 2601
output: results/calibrate-fig2
set:
  schedule.transient_cycles: 15
  schedule.averaged_cycles: 100
  guard.max_overlap_fraction: 2.0 # as sweeps/damping.yaml
calibrate:
  factors:
    container.width: {uniform: [70, 100]}
    material.tangential: {choice: [haff_werner, cundall_strack, haff_werner_paper_slip]}
    material.mu: {uniform: [0.2, 0.8]}
    container.material.mu: {uniform: [0.0, 1.0]}
    # Up to 1500 /s: Verlet at dt = 3e-5 s needs gamma_s < 2200 here (sweeps/screen.yaml).
    material.gamma_s: {loguniform: [100, 1500]}
  targets:
    - {response: W, gamma_n: 1.0e4, value: -0.1, sd: 0.05, discrepancy_sd: 0.02}
    - {response: W, gamma_n: 200, value: 0, sd: 0.05, discrepancy_sd: 0.02}
    - {response: surface, gamma_n: 1.0e4, value: 60, sd: 3, discrepancy_sd: 1}
  replicas: 2
  waves: {first: 15, per_wave: 8, candidates: 5000, max: 4, cut: 3}
