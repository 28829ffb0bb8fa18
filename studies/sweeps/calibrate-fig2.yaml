# IN PROGRESS (issue 26 part 4; five waves done, the confirmations running): the calibration of the model's unstated details to the
# paper's Fig. 2 by history matching (docs/calibration.md, "The calibrate study kind"). Its waves'
# files are results/calibrate-fig2/waves/ (copied from the results folder after wave 5). `build/study run sweeps/calibrate-fig2.yaml --dry-run` (from the
# repository root) lists wave 1's 360 runs without making any; with --out at a results folder,
# every wave's runs so far.
#
# Targets, first readings of the paper's text, to be argued before the run:
# - transitions, the paper's own column readings as continuous per-run responses
#   (analysis/run/observables.cpp), read off a log axis: ln_sd 0.26 (+-30 % in gamma_n):
#   gamma_1 ~ 2000 where S, the mean u_x of the top band at x = 0.3 L, crosses 0 (the white
#   surface shades of the paper's Fig. 2), and gamma_2 ~ 200 where W, the mean u_y of the wall
#   column at x = 0.1 L over the bed, crosses 0 (the downward flow along the wall vanishes: the
#   project's wall_flow transition); discrepancy 0.01 cm per interval each, about their block
#   errors in the fully averaged studies. The first draft read gamma_2 from D_ho (the downward
#   band alone); wave 1 showed it cannot be emulated: D_ho chooses its region where the flow is
#   most downward, and with no downward flow that is a single row whose mirror value jumps
#   (1e-4 to 6.3 cm per interval between neighbouring gamma_n of one point), so its emulator
#   failed leave-one-out (42 of 60 within 2 sd, 48 needed) where W's, a plain mean, passes. W
#   replaced it before wave 2 (wave 1's runs are the same runs; wave 2 was redesigned). In the stated
#   model (docs/results.md, the converged 75 cm box) S < 0 at every gamma_n in [50, 4e4] and W
#   crosses 0 near 950 (wall_flow 969 and 931), 5x the paper's 200: this is what the targets ask
#   the details to change;
# - W < 0 at gamma_n = 1e4 (grains slide down the walls at high damping; fixes the direction of
#   the crossing, which a transition target leaves open): -0.1 +- 0.05;
# - the free surface at y ~ 60 cm at gamma_n = 1e4 (the paper's L = 100 box): 60 +- 3.
#
# Factors. The bed depth both ways: the grain count 600..1600 and the box width 70..130 cm are
# both factors, so the box holds the line N = 600..1600 at L = 100 and the line L = 70..130 at
# N = 1000 (and every combination between). The drive speed at the paper's 16.1 g (A (2 pi f)^2
# fixed: A = 4 s^2 cm, f = 10 / s Hz) and the wall-particle size s (wall radii [0.6, 1.4] s cm;
# the bottom row follows, bottom_radii: same) are coupled factors as in sweeps/search.yaml. The
# tangential law takes the three readings that dissipate (haff_werner_paper, the printed signs
# without the slip, gains energy at walls and stops on the guard: docs/model.md §1.4), one
# emulator set each. Left at the paper scene's values, for the cost (each would double the
# levels and the runs): the walls' m_eff (pair; in the lower half for the wall flow in the
# screening, docs/results.md "The screening: nine details ...", though its PRCC on Q is -0.39 at
# 1e4) and the bottom (particles; 3rd for the wall flow at gamma_n 200 there, PRCC on Q 0.29-0.31:
# leaving it out is a limit of this draft), and the stiffness (the restitution at each gamma_n
# stays the paper's). Guard stops (fine
# linings, fast drives) remove their own gamma_n from the emulators' training, never evidence
# against a region (docs/calibration.md, "Failed runs"); read summary.csv's `failed` column.
#
# Every point runs at the 5 gamma_n of the grid (the value targets' 1e4 is one of them) x 2
# replicas: a wave of n points per level costs n x 3 x 5 x 2 runs (wave 1: 12 points, 360 runs;
# later waves 6 points, 180 runs). Measured (summary.csv's run_seconds; docs/calibration.md, "The
# Fig. 2 calibration"): wave 1 360 runs, 30 guard stops, 10 463 run-seconds; wave 2 180, 5,
# 5 344; wave 3 180, 2, 2 138 (smaller beds and slower drives inside the space kept): 5.0
# CPU-hours for three waves, so max was raised from 3 to 5 (wave 3 still kept only 0.656 of the
# space wave 2 had kept); waves 4 and 5: 180 runs each, 0 and 3 guard stops, 1 945 and 2 819
# run-seconds: 1 080 runs, 6.3 CPU-hours in all.
# With the first rule (a point with any failed run dropped) two levels had 7-8 of 12 points in
# wave 1, too few to fit; with the failed gamma_n dropped alone each level trains on 51 of its
# 60 (point, gamma_n) entries.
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
    grains.count: {integer: [600, 1600]}
    container.width: {uniform: [70, 130]}
    material.tangential: {choice: [haff_werner, cundall_strack, haff_werner_paper_slip]}
    material.mu: {uniform: [0.2, 0.8]}
    container.material.mu: {uniform: [0.0, 1.0]}
    # Up to 1500 /s: Verlet at dt = 3e-5 s needs gamma_s < 2200 here (sweeps/screen.yaml).
    material.gamma_s: {loguniform: [100, 1500]}
    # From 0.7: the finest linings of sweeps/screen.yaml stopped on the overlap guard.
    wall_size:
      loguniform: [0.7, 1.6]
      set:
        container.wall_radii.min: {times: 0.6}
        container.wall_radii.max: {times: 1.4}
    # Drive speed A 2 pi f = 251 s cm/s at A (2 pi f)^2 = 16.1 g.
    drive_speed:
      loguniform: [0.7, 1.4]
      set:
        drive.amplitude: {times: 4, power: 2}
        drive.frequency: {times: 10, power: -1}
  targets:
    # The paper's own readings as continuous responses (docs/results.md, the converged 75 cm
    # box): gamma_1 where the surface u_x at x = 0.3 L turns positive (S crosses 0), gamma_2 where
    # the downward flow of the wall column at x = 0.1 L vanishes (W crosses 0: the project's
    # wall_flow reading, not D_ho, whose region selection makes it a poor emulator response:
    # see the header); +-30 % in gamma_n by eye.
    - {response: S, crosses: 0, at_gamma_n: 2000, ln_sd: 0.26, discrepancy_sd: 0.01}
    - {response: W, crosses: 0, at_gamma_n: 200, ln_sd: 0.26, discrepancy_sd: 0.01}
    - {response: W, gamma_n: 1.0e4, value: -0.1, sd: 0.05, discrepancy_sd: 0.02}
    - {response: surface, gamma_n: 1.0e4, value: 60, sd: 3, discrepancy_sd: 1}
  # Both transitions inside, by 1.6 to 2.7 ln_sd on either side (ln 300/200 = 0.41, ln 200/100
  # = ln 2000/1000 = 0.69, ln 3000/2000 = 0.41); 1e4 is the value targets'.
  gamma_n: [100, 300, 1000, 3000, 1.0e4]
  replicas: 2
  waves: {first: 12, per_wave: 6, candidates: 5000, max: 5, cut: 3}
