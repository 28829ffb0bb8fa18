# A small version of the paper's system for CI and quick looks (runs in seconds): same material,
# drive and radii as paper.yaml, 150 grains in a 30 x 40 cm box, 3 + 6 cycles, velocity Verlet.
# cgs units. Schema: docs/scene-file.md; omitted keys take the defaults listed there.
name: unstable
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

# Drive, §1.1: amplitude in cm, frequency in Hz.
drive:
  amplitude: 4
  frequency: 10

# Velocity Verlet, §4.2; dt in s (§3).
integrator:
  scheme: verlet
  dt: 4.0e-4

# Default settling; few cycles (§5.1, §7.8).
schedule:
  transient_cycles: 3
  averaged_cycles: 6
  snapshots_per_cycle: 2

# Field cells in cm, up to the top of the side walls (§5.1); blocks of 2 cycles, so the
# 6 averaged cycles give 3 blocks for the standard errors.
output:
  field_cell: 2.0
  field_height: 40.0
  block_cycles: 2
  ledger: true
