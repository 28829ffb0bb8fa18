# What decides the wall-flow direction: one model detail changed at a time from the paper scene
# (the variant "stated model"), at gamma_n = 1e4, 2000 and 200 with 2 seeds, 15 transient + 60
# averaged cycles. `study analyze results/sensitivity` tabulates per variant and gamma_n the
# surface-roll indicator S (x = 30), the bulk-roll indicator D (x = 10), the mean vertical flow
# at the wall column, the surface height and the regime (docs/results.md). 20 variants, 120 runs.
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
variants:
  - {name: stated model}
  - {name: Cundall-Strack spring, set: {material.tangential: cundall_strack}}
  - {name: paper torque signs, set: {material.tangential: haff_werner_paper}}
  - {name: no friction, set: {material.tangential: none}}
  - {name: frictionless walls, set: {container.material.mu: 0}}
  - {name: rough walls, set: {container.material.mu: 1.0}}
  - {name: disc masses and inertia, set: {grains.mass: disc, grains.inertia_factor: 0.5}}
  - {name: no force clamp, set: {material.clamp: none}}
  - {name: 1500 grains, set: {grains.count: 1500}}
  # The same 16 g at half and double the drive speed.
  - {name: half drive speed, set: {drive.amplitude: 2, drive.frequency: 14.1421356237}}
  - {name: double drive speed, set: {drive.amplitude: 8, drive.frequency: 7.07106781187}}
  - {name: 1300 grains, set: {grains.count: 1300}}
  - {name: 75 cm box, set: {container.width: 75}}
  # The same A 2 pi f / sqrt(L g) at half and double the acceleration.
  - {name: half acceleration, set: {drive.amplitude: 2, drive.frequency: 20}}
  - {name: double acceleration, set: {drive.amplitude: 8, drive.frequency: 5}}
  - {name: fine wall particles, set: {container.wall_radii.min: 0.3, container.wall_radii.max: 0.7}}
  - {name: coarse wall particles, set: {container.wall_radii.min: 1.4, container.wall_radii.max: 2.2}}
  - {name: wall particles 0.25 cm apart, set: {container.wall_gap: 0.25}}
  - {name: 1 cm field cells, set: {output.field_cell: 1.0}}
  - {name: snapshots a quarter cycle later, set: {schedule.snapshot_phase: 0.25}}
analysis:
  kind: sensitivity
