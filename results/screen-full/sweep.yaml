# The screening of the search's model space (issue 13, part 3): which details of the model, and
# which of them through interactions or non-linear effects, decide the wall flow and the roll
# regime, at the four gamma_n of the paper's sequence (1e4, 2000, 200, 50). A Morris design
# (docs/studies.md, "Sampled designs") over the nine factors of search.yaml, with the box width
# over the whole range from a deep bed to the paper's box (60-100 cm with 1000 grains: h/L about
# 1.1 to 0.44), from the paper scene, 15 transient + 60 averaged cycles as screen.yaml and
# search.yaml. 6 trajectories of 10 points at each gamma_n: 240 runs, one seed each (about 50 min
# on two cores). `study analyze results/screen-full` writes mu*, mu and sigma (with bootstrap
# intervals) per gamma_n for the wall-column flow, S, D, the surface, the topology's order
# parameters (dominance Q, G_bulk, G_surface) and the class fractions of both regimes
# (docs/analysis.md, "Global sensitivity"; docs/results.md, "The screening").
name: screen-full
scene: ../scenes/paper.yaml
seed: 7013
output: results/screen-full
set:
  schedule.transient_cycles: 15
  schedule.averaged_cycles: 60
  guard.max_overlap_fraction: 2.0 # as sweeps/damping.yaml
vary:
  material.gamma_n: [1.0e4, 2000, 200, 50]
sample:
  method: morris
  count: 6 # trajectories
  levels: 4
  factors:
    container.width: {uniform: [60, 100]} # h/L about 1.1 to 0.44 with 1000 grains
    material.tangential: {choice: [haff_werner, cundall_strack, haff_werner_paper_slip]}
    material.mu: {uniform: [0.2, 0.8]}
    container.material.mu: {uniform: [0.0, 1.0]}
    # Up to 1500 /s: Verlet at dt = 3e-5 s needs gamma_s < 2200 here (screen.yaml).
    material.gamma_s: {loguniform: [100, 1500]}
    # Wall-particle radii [0.6, 1.4] cm scaled by s (the bottom row follows: bottom_radii same);
    # from 0.7 as search.yaml (finer linings stop on the overlap guard).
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
  responses: [uy_wall, S, D, surface, dominance, G_bulk, G_surface, regime, regime_topology]
  sequence: # the paper's: surface rolls appear near gamma_n 2000, bulk rolls vanish near 200
    response: regime_topology # the classifier that sees a surface cell below the column's band
    values: [1.0e4, 2000, 200, 50]
    classes: [bulk rolls only, coexisting, coexisting, surface rolls only]
