# The numerical-stability study's base scene (studies/sweeps/stability.yaml; docs/validation.md, "Numerical stability"): studies/scenes/small.yaml (150 grains in a 30 x 40 cm box, the paper's material and
# radii, drive scaled to the paper's A 2 pi f / sqrt(L g)) shortened to 1 + 2 cycles, so that one
# run takes seconds. cgs units. Schema: docs/scene-file.md.
name: stability
seed: 5

container:
  width: 30
  wall_height: 40
  wall_radii: {min: 0.6, max: 1.4}

grains:
  count: 150
  radii: {min: 0.6, max: 1.4}
  density: 2.0

material:
  y_eff: 1.0e8
  gamma_n: 1.0e3
  gamma_s: 1.0e3
  mu: 0.5
  clamp: zero
  tangential: haff_werner

gravity: 981 # cm/s^2

drive:
  amplitude: 2.18 # cm
  frequency: 10   # Hz

# The sweep sets the scheme and dt of every case.
integrator:
  scheme: verlet
  dt: auto

schedule:
  transient_cycles: 1
  averaged_cycles: 2
  snapshots_per_cycle: 2

# The energy ledger is on: it is the check of every completed run (and the energy guard's input).
output:
  field_cell: 2.0
  field_height: 40.0
  block_cycles: 1
  ledger: true
