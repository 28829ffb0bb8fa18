# CI-sized shaken box (issue 6, "Transition locations in CI"): 380 grains in a 40 cm box, the
# paper's model and material otherwise. Scaling from the paper's system (L = 100 cm, A = 4 cm,
# f = 10 Hz): the peak acceleration Gamma = A (2 pi f)^2 / g = 16 and the dimensionless drive
# velocity V = A 2 pi f / sqrt(L g) = 0.80 are both kept, which fixes A / L = V^2 / Gamma = 0.04:
# A = 1.6 cm and f = 20 sqrt(g / L) / (2 pi) = 15.76 Hz, so the drive is geometrically similar to
# the paper's (the grains, 1.2-2.8 cm, are not: d / L is 2.5x the paper's). The bed is deep
# (surface ~ 45 cm = 1.1 L): at the paper's fill (surface 0.44 L) the wall flow is upward at every
# gamma_n; in a bed this deep the model shows the paper's bulk rolls (down at the walls) at high
# damping and loses them as gamma_n falls (docs/results.md). About 5 s a run at 20 + 100 cycles.
name: ci
seed: 1

# Box, docs/model.md §1.1: side walls lined with glued particles (same distribution as the grains)
# up to wall_height, continued upward by a flat wall. cm.
container:
  width: 40
  wall_height: 60
  wall_radii: {min: 0.6, max: 1.4}
  flat_backing: true

# Mobile grains, §1.1-1.2: radii uniform in [min, max] (cm), sphere masses from density (g/cm^3),
# I = inertia_factor m R^2 (0.4: spheres).
grains:
  count: 380
  radii: {min: 0.6, max: 1.4}
  density: 2.0
  inertia_factor: 0.4

# Contact law. §1.3 viscoelastic Hertz: y_eff = Y/(1-nu^2) (dyn/cm^2), gamma_n (g/(cm s)),
# attractive force clamped at zero. §1.4 Haff-Werner tangential: gamma_s (1/s), Coulomb mu;
# wall contacts use the pair's m_eff (§7.4).
material:
  y_eff: 1.0e8
  gamma_n: 1.0e3
  gamma_s: 1.0e3
  mu: 0.5
  clamp: zero
  tangential: haff_werner
  wall_meff: pair

gravity: 981 # cm/s^2, acting in -y

# Drive: x_box(t) = amplitude sin(2 pi frequency t); cm, Hz (peak velocity 158 cm/s, 16 g).
drive:
  amplitude: 1.6
  frequency: 15.7603

# Time stepping, chosen from the accuracy studies (docs/validation.md, "Accuracy and cost";
# results/accuracy-bed): velocity Verlet at dt = 3e-5 s is the cheapest (integrator, dt) whose
# worst head-on restitution error is < 1e-3 (4.7e-4), whose averaged field and roll indicators
# at gamma_n = 1e3 are within seed noise of Gear-6 at 2.5e-6 s, and whose energy ledger closes to
# < 1e-3 of the wall work (7.4e-4). The paper's Gear-6 needs dt <= 1e-5 s: at 2e-5 its sticking
# Haff-Werner contacts leave its damping-stability interval (ledger residual 50 % of the wall
# work). dt in s; dt_fraction is used only with dt: auto.
integrator:
  scheme: verlet
  dt: 3.0e-5
  dt_fraction: 0.02

# Verlet-list skin in cm, §3 (overlaps reach 15-30 % of R: skins >= 0.5 cm); 0.8 measured fastest
# (fewer rebuilds than 0.5, 0.3; no gain beyond).
neighbor:
  skin: 0.8

# Settling under gravity (raised damping, s and cm/s), then transient and averaged drive cycles
# (20 + 100 here; sweeps/ci-transitions-reference.yaml checks them against 50 + 300), 2 field
# snapshots per cycle (§5.1).
schedule:
  settle: {gamma_n: 1.0e4, v_rest: 1.0, check_interval: 0.01, max_time: 10.0}
  transient_cycles: 20
  averaged_cycles: 100
  snapshots_per_cycle: 2

# Cycle-averaged displacement field on cells of about one diameter (cm) up to field_height,
# container frame (§5.1); energy ledger per cycle; no particle snapshots.
output:
  field_cell: 2.0
  field_height: 60.0
  block_cycles: 10
  ledger: true
  snapshot_every: 0

# Stability guard: a grain above max_height (cm) is lost; max_overlap_fraction (stop when an
# overlap exceeds this fraction of the smaller radius) keeps its default.
guard:
  max_height: 1.0e5
  max_overlap_fraction: 2.0 # as sweeps/damping.yaml
