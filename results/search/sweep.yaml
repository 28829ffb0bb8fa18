# The focused search for the paper's sequence (issue 13, part 3): where, if anywhere, in the model
# space do the rolls go from bulk rolls only at gamma_n = 1e4 through coexisting rolls to surface
# rolls only at 50? The screening (screen.yaml) and the (gamma_n, h/L) phase map (phase-depth.yaml)
# found the wall flow set by the bed depth over the box width h/L first and reversing with gamma_n
# only in a band of h/L around 0.65-0.9; this design samples that band (1000 grains in boxes
# 70-86 cm wide) together with every other detail of the model that the paper leaves open: the
# tangential law (Haff-Werner, the Cundall-Strack spring, the printed torques with the dissipative
# slip), mu, the wall particles' mu, gamma_s, the wall particles' size, the bottom (a row of
# particles or a flat floor), m_eff at wall contacts (the pair's or the grain's) and the drive speed
# at the paper's peak acceleration, crossed with gamma_n = 1e4, 2000, 200, 50.
# 32 Sobol points x 4 gamma_n, one seed each, 15 transient + 60 averaged cycles (as screen.yaml):
# 128 runs. `study analyze results/search` ranks the factors (partial rank correlations per
# gamma_n) and scores every point's sequence of regimes against the paper's (docs/analysis.md,
# "Target sequence"; docs/results.md, "The search").
name: search
scene: ../scenes/paper.yaml
seed: 9013
output: results/search
set:
  schedule.transient_cycles: 15
  schedule.averaged_cycles: 60
  guard.max_overlap_fraction: 2.0 # as sweeps/damping.yaml
vary:
  material.gamma_n: [1.0e4, 2000, 200, 50]
sample:
  method: sobol
  count: 32
  factors:
    container.width: {uniform: [70, 86]} # h/L about 0.95 to 0.6 with 1000 grains
    material.tangential: {choice: [haff_werner, cundall_strack, haff_werner_paper_slip]}
    material.mu: {uniform: [0.2, 0.8]}
    container.material.mu: {uniform: [0.0, 1.0]}
    # Up to 1500 /s: Verlet at dt = 3e-5 s needs gamma_s < 2200 here (screen.yaml).
    material.gamma_s: {loguniform: [100, 1500]}
    # Wall-particle radii [0.6, 1.4] cm scaled by s (the bottom row follows: bottom_radii same);
    # from 0.7: the finest linings of screen.yaml stopped on the overlap guard.
    wall_size:
      loguniform: [0.7, 1.6]
      set:
        container.wall_radii.min: {times: 0.6}
        container.wall_radii.max: {times: 1.4}
    container.bottom: {choice: [particles, flat]}
    material.wall_meff: {choice: [pair, grain]}
    # Drive speed A 2 pi f = 251 s cm/s at A (2 pi f)^2 = 16.1 g.
    drive_speed:
      loguniform: [0.7, 1.4]
      set:
        drive.amplitude: {times: 4, power: 2}
        drive.frequency: {times: 10, power: -1}
analysis:
  kind: sensitivity-global
  responses: [uy_wall, S, D, surface, regime, regime_topology]
  sequence: # the paper's: surface rolls appear near gamma_n 2000, bulk rolls vanish near 200
    values: [1.0e4, 2000, 200, 50]
    classes: [bulk rolls only, coexisting, coexisting, surface rolls only]
