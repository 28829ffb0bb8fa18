# The golden scene (tests/golden/golden.sh, docs/validation.md "Golden runs"): a short run of 60
# grains, dropped onto the floor (settling ends with the free fall, v_rest being out of reach)
# and shaken for one cycle: long enough that every part of the contact law acts (grain-grain and
# grain-wall contacts, impacts, slip, rolling) and short enough that its 48 variants
# (tests/data/golden/sweep.yaml) run in seconds, the unstable ones (the paper's torque signs,
# elastic contacts) included. dt = 5e-6 s is inside Gear-6's damping interval. cgs units, schema
# docs/scene-file.md.
name: golden
seed: 7

container:
  width: 24
  wall_height: 16
  wall_radii: {min: 0.6, max: 1.4}

grains:
  count: 60
  radii: {min: 0.6, max: 1.4}
  density: 2.0

material:
  y_eff: 1.0e8
  gamma_n: 1.0e3
  gamma_s: 1.0e3
  gamma_t: 1.0e3
  mu: 0.5
  mu_roll: 0.1
  clamp: zero
  tangential: haff_werner

gravity: 981

# A 2 pi f / sqrt(L g) = 0.80 as in small.yaml, for L = 24 cm; a short cycle (25 ms), in which
# even the paper's torque signs, which feed energy into the spins, do not yet blow up.
drive:
  amplitude: 0.49
  frequency: 40

integrator:
  scheme: verlet
  dt: 5.0e-6

schedule:
  settle: {v_rest: 1.0e5, check_interval: 0.01}
  transient_cycles: 0
  averaged_cycles: 1
  snapshots_per_cycle: 4

output:
  field_cell: 2.0
  field_height: 16.0
  block_cycles: 1
  ledger: true

# The paper's torque signs do work the ledger does not book (docs/model.md §7.1): its residual
# guard would stop those runs; the golden runs pin bits, not the balance.
guard:
  max_ledger_residual: 1.0e6
