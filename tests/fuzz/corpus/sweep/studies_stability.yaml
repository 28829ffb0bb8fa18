# Issue 5, numerical stability: studies/scenes/stability.yaml (the small scene, 1 + 2 cycles)
# pushed past its stable step, to stiff damping, violent drives, small grains and overlapping
# starts, each case also with `dt: auto`. Every unstable run must be stopped by the guard with a
# diagnosis before a non-finite value or a runaway energy reaches its output; every completed run
# must close its energy ledger; every `dt: auto` run must complete at a step at or below the
# stable limit. `study analyze results/stability` checks all three and exits 1 on a violation
# (docs/validation.md, "Numerical stability"). 38 runs, ~2 min on 2 cores.
#
# Stable limit (analysis/stability/stability.hpp step_limits, recomputed per run in the report):
# dt_stable = min(c_osc / omega, c_damp / lambda), omega = sqrt(k_lin / m_eff) of the stiffest
# contact (k_lin = y_eff sqrt(R_eff xi) at the elastic Hertz impact overlap xi for the drive speed
# 2 pi f A; here the R = 0.6 grain pair: omega = 3693 /s), c_osc = 2 for Verlet (omega dt < 2),
# 0.6 for Gear-6 (1 % amplitude growth per period); lambda = 1.455e4 /s the largest damping rate of
# `dt: auto` (engine/run/setup.hpp damping_rate: 4 contacts x [(1 + 1/kappa) gamma_s + normal
# dashpot]) and c_damp its damping limit (Verlet 1.0, Gear-6 0.163). On the base scene the damping
# limit is the smaller one for both schemes: Verlet 1.0 / 1.455e4 = 6.875e-5 s (the oscillation
# limit 2/3693 = 5.4e-4 s), Gear-6 0.163 / 1.455e4 = 1.121e-5 s (0.6/3693 = 1.6e-4 s). Rows 1-8:
# 1x, 2x, 4x that limit and auto. The other cases (gamma_n 1e5 and 1e6, A = 20 cm, f = 50 Hz,
# radii 0.1-0.2 cm, lattice overlap 0.5 and 0.9 R_max) run at the production steps of the small
# scene (Verlet 2e-5 s, Gear-6 1e-5 s: beyond the stable limit wherever the case lowers it) and
# with dt: auto. A = 20 cm at 10 Hz is an 80 g shake of a 30 cm box: grains are pushed through the
# particle lining of the side walls and collide at ~5000 cm/s above them, whatever the step (the
# same grain crosses the wall at the same place with half the auto step), so rows 37-40 repeat it
# with a denser lining (container.wall_gap -0.5: wall particles overlap by 0.5 cm) and the largest
# overlap limit (2 R, as sweeps/damping.yaml) to test dt: auto where the box can hold the bed; the
# default-lining A = 20 case runs at the fixed steps only (its dt: auto runs lose the same grain
# through the lining as the fixed steps do: a property of the scene, not of the step). 38 runs.
name: stability
scene: ../scenes/stability.yaml
seed: 5005
output: results/stability
zip:
  - integrator.scheme: [verlet, verlet, verlet, verlet, gear6, gear6, gear6, gear6,
                        verlet, gear6, verlet, gear6, verlet, gear6, verlet, gear6,
                        verlet, gear6, verlet, gear6, verlet, gear6, verlet, gear6,
                        verlet, gear6, verlet, gear6, verlet, gear6, verlet, gear6,
                        verlet, gear6, verlet, gear6, verlet, gear6]
    integrator.dt: [6.875e-05, 0.0001375, 0.000275, auto, 1.121e-05, 2.242e-05, 4.484e-05, auto,
                    2e-05, 1e-05, auto, auto, 2e-05, 1e-05, auto, auto,
                    2e-05, 1e-05, 2e-05, 1e-05, auto, auto, 2e-05, 1e-05,
                    auto, auto, 2e-05, 1e-05, auto, auto, 2e-05, 1e-05,
                    auto, auto, 2e-05, 1e-05, auto, auto]
    material.gamma_n: [1.0e3, 1.0e3, 1.0e3, 1.0e3, 1.0e3, 1.0e3, 1.0e3, 1.0e3,
                       1.0e5, 1.0e5, 1.0e5, 1.0e5, 1.0e6, 1.0e6, 1.0e6, 1.0e6,
                       1.0e3, 1.0e3, 1.0e3, 1.0e3, 1.0e3, 1.0e3, 1.0e3, 1.0e3,
                       1.0e3, 1.0e3, 1.0e3, 1.0e3, 1.0e3, 1.0e3, 1.0e3, 1.0e3,
                       1.0e3, 1.0e3, 1.0e3, 1.0e3, 1.0e3, 1.0e3]
    drive.amplitude: [2.18, 2.18, 2.18, 2.18, 2.18, 2.18, 2.18, 2.18,
                      2.18, 2.18, 2.18, 2.18, 2.18, 2.18, 2.18, 2.18,
                      20, 20, 2.18, 2.18, 2.18, 2.18, 2.18, 2.18,
                      2.18, 2.18, 2.18, 2.18, 2.18, 2.18, 2.18, 2.18,
                      2.18, 2.18, 20, 20, 20, 20]
    drive.frequency: [10, 10, 10, 10, 10, 10, 10, 10,
                      10, 10, 10, 10, 10, 10, 10, 10,
                      10, 10, 50, 50, 50, 50, 10, 10,
                      10, 10, 10, 10, 10, 10, 10, 10,
                      10, 10, 10, 10, 10, 10]
    grains.radii.min: [0.6, 0.6, 0.6, 0.6, 0.6, 0.6, 0.6, 0.6,
                       0.6, 0.6, 0.6, 0.6, 0.6, 0.6, 0.6, 0.6,
                       0.6, 0.6, 0.6, 0.6, 0.6, 0.6, 0.1, 0.1,
                       0.1, 0.1, 0.6, 0.6, 0.6, 0.6, 0.6, 0.6,
                       0.6, 0.6, 0.6, 0.6, 0.6, 0.6]
    grains.radii.max: [1.4, 1.4, 1.4, 1.4, 1.4, 1.4, 1.4, 1.4,
                       1.4, 1.4, 1.4, 1.4, 1.4, 1.4, 1.4, 1.4,
                       1.4, 1.4, 1.4, 1.4, 1.4, 1.4, 0.2, 0.2,
                       0.2, 0.2, 1.4, 1.4, 1.4, 1.4, 1.4, 1.4,
                       1.4, 1.4, 1.4, 1.4, 1.4, 1.4]
    grains.start_overlap: [0, 0, 0, 0, 0, 0, 0, 0,
                           0, 0, 0, 0, 0, 0, 0, 0,
                           0, 0, 0, 0, 0, 0, 0, 0,
                           0, 0, 0.5, 0.5, 0.5, 0.5, 0.9, 0.9,
                           0.9, 0.9, 0, 0, 0, 0]
    container.wall_gap: [0, 0, 0, 0, 0, 0, 0, 0,
                         0, 0, 0, 0, 0, 0, 0, 0,
                         0, 0, 0, 0, 0, 0, 0, 0,
                         0, 0, 0, 0, 0, 0, 0, 0,
                         0, 0, -0.5, -0.5, -0.5, -0.5]
    guard.max_overlap_fraction: [1.5, 1.5, 1.5, 1.5, 1.5, 1.5, 1.5, 1.5,
                                 1.5, 1.5, 1.5, 1.5, 1.5, 1.5, 1.5, 1.5,
                                 1.5, 1.5, 1.5, 1.5, 1.5, 1.5, 1.5, 1.5,
                                 1.5, 1.5, 1.5, 1.5, 1.5, 1.5, 1.5, 1.5,
                                 1.5, 1.5, 2.0, 2.0, 2.0, 2.0]
analysis:
  kind: stability
