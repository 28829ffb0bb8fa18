# A tiny scene for the study runner tests: studies/scenes/small.yaml with 1 + 2 cycles.
# cgs units. Schema: docs/scene-file.md; omitted keys take the defaults listed there.
name: tiny
seed: 1

# Box, docs/model.md §1.1 (cm).
container:
  width: 30
  wall_height: 40
  wall_radii: {min: 0.6, max: 1.4}

# Grains, §1.1-1.2: radii in cm, density in g/cm^3.
grains:
  count: 150
  radii: {min: 0.6, max: 1.4}
  density: 2.0

# Viscoelastic Hertz (§1.3) and Haff-Werner (§1.4), as in paper.yaml.
material:
  y_eff: 1.0e8
  gamma_n: 1.0e3
  gamma_s: 1.0e3
  mu: 0.5
  clamp: zero
  tangential: haff_werner

gravity: 981 # cm/s^2

# Drive, §1.1: amplitude in cm, frequency in Hz; as in small.yaml (A 2 pi f / sqrt(L g) = 0.80).
drive:
  amplitude: 2.18
  frequency: 10

# Velocity Verlet, §4.2; dt in s (§3).
integrator:
  scheme: verlet
  dt: 2.0e-5

# Quick settling (at rest below 10 cm/s); few cycles (§5.1, §7.8).
schedule:
  settle: {v_rest: 10}
  transient_cycles: 1
  averaged_cycles: 2
  snapshots_per_cycle: 2

# Field cells in cm, up to the top of the side walls (§5.1); blocks of 2 cycles.
output:
  field_cell: 2.0
  field_height: 40.0
  block_cycles: 2
  ledger: true
