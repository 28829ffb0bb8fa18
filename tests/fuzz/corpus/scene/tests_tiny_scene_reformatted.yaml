# tiny_scene.yaml reformatted: flow style, other key order, numbers spelled differently. Its runs
# must keep the same ids (tests/unit/study/test_sweep.cpp).
output: {ledger: true, block_cycles: 2, field_height: 40, field_cell: 2}
schedule: {snapshots_per_cycle: 2, averaged_cycles: 2, transient_cycles: 1, settle: {v_rest: 1e1}}
integrator: {dt: 0.00002, scheme: verlet}
drive: {frequency: 10.0, amplitude: 218e-2}
gravity: 9.81e2
material: {tangential: haff_werner, clamp: zero, mu: 0.50, gamma_s: 1000, gamma_n: 1000, y_eff: 100000000}
grains: {density: 2, radii: {max: 1.4, min: 0.6}, count: 150}
container: {wall_radii: {max: 1.40, min: 0.60}, wall_height: 40, width: 30}
seed: 99
name: tiny
