# Issue 6, what decides the wall-flow direction: one model detail changed at a time from the paper
# scene (row 1 of the zip group is the stated model), at gamma_n = 1e4, 2000 and 200 with 2 seeds,
# 15 transient + 60 averaged cycles. `study analyze results/sensitivity` tabulates per
# variant and gamma_n the surface-roll indicator S (x = 30), the bulk-roll indicator D (x = 10),
# the mean vertical flow at the wall column, the surface height and the regime (README, "Results").
# Variants: Cundall-Strack spring (true static friction); the paper's printed torque signs; no
# friction anywhere; frictionless and rough walls (mu_wall 0, 1); disc masses and inertia; no
# force clamping; a deeper bed (1500 and 1300 grains; 1000 grains in a 75 cm box); the same 16 g
# at half and double the drive speed; the same dimensionless drive velocity A 2 pi f / sqrt(L g)
# at half and double the acceleration; finer and coarser wall particles; wall particles 0.25 cm
# apart; the averaging on 1 cm cells; snapshots a quarter cycle later. 20 variants, 120 runs.
name: sensitivity
scene: ../scenes/paper.yaml
seed: 6001
replicas: 2
output: results/sensitivity
set:
  schedule.transient_cycles: 15
  schedule.averaged_cycles: 60
  guard.max_overlap_fraction: 2.0 # as sweeps/damping.yaml
vary:
  material.gamma_n: [1.0e4, 2000, 200]
zip:
  - material.tangential: [haff_werner, cundall_strack, haff_werner_paper, none, haff_werner, haff_werner, haff_werner, haff_werner, haff_werner, haff_werner, haff_werner, haff_werner, haff_werner, haff_werner, haff_werner, haff_werner, haff_werner, haff_werner, haff_werner, haff_werner]
    container.material.mu: [same, same, same, same, 0, 1.0, same, same, same, same, same, same, same, same, same, same, same, same, same, same]
    grains.mass: [sphere, sphere, sphere, sphere, sphere, sphere, disc, sphere, sphere, sphere, sphere, sphere, sphere, sphere, sphere, sphere, sphere, sphere, sphere, sphere]
    grains.inertia_factor: [0.4, 0.4, 0.4, 0.4, 0.4, 0.4, 0.5, 0.4, 0.4, 0.4, 0.4, 0.4, 0.4, 0.4, 0.4, 0.4, 0.4, 0.4, 0.4, 0.4]
    material.clamp: [zero, zero, zero, zero, zero, zero, zero, none, zero, zero, zero, zero, zero, zero, zero, zero, zero, zero, zero, zero]
    grains.count: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1500, 1000, 1000, 1300, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    drive.amplitude: [4, 4, 4, 4, 4, 4, 4, 4, 4, 2, 8, 4, 4, 2, 8, 4, 4, 4, 4, 4]
    drive.frequency: [10, 10, 10, 10, 10, 10, 10, 10, 10, 14.1421356237, 7.07106781187, 10, 10, 20, 5, 10, 10, 10, 10, 10]
    container.wall_radii.min: [0.6, 0.6, 0.6, 0.6, 0.6, 0.6, 0.6, 0.6, 0.6, 0.6, 0.6, 0.6, 0.6, 0.6, 0.6, 0.3, 1.4, 0.6, 0.6, 0.6]
    container.wall_radii.max: [1.4, 1.4, 1.4, 1.4, 1.4, 1.4, 1.4, 1.4, 1.4, 1.4, 1.4, 1.4, 1.4, 1.4, 1.4, 0.7, 2.2, 1.4, 1.4, 1.4]
    container.wall_gap: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.25, 0, 0]
    container.width: [100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 75, 100, 100, 100, 100, 100, 100, 100]
    output.field_cell: [2.0, 2.0, 2.0, 2.0, 2.0, 2.0, 2.0, 2.0, 2.0, 2.0, 2.0, 2.0, 2.0, 2.0, 2.0, 2.0, 2.0, 2.0, 1.0, 2.0]
    schedule.snapshot_phase: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.25]
analysis:
  kind: sensitivity
