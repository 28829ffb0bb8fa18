# Issue 5, bed-level accuracy: every (integrator, dt) on the shaken paper scene at gamma_n = 1e3,
# 3 seeds each, 30 transient + 120 averaged cycles. `study analyze results/accuracy-bed` compares
# each point's averaged displacement field and transition indicators with the finest Gear-6 step,
# set against the seed-to-seed scatter, and reports the ledger residual and the wall time per
# cycle (docs/validation.md, "Accuracy and cost"). Gear-6 at 4e-5 is expected to fail: it is past the
# damping-stability limit of sticking Haff-Werner contacts (lambda dt > 0.163).
name: accuracy-bed
scene: ../scenes/paper.yaml
seed: 5001
replicas: 3
output: results/accuracy-bed
set:
  material.gamma_n: 1.0e3
  schedule.transient_cycles: 30
  schedule.averaged_cycles: 120
zip:
  - integrator.scheme: [gear6, gear6, gear6, gear6, gear6, verlet, verlet, verlet, verlet, verlet]
    integrator.dt: [2.5e-6, 5.0e-6, 1.0e-5, 2.0e-5, 4.0e-5, 5.0e-6, 1.0e-5, 2.0e-5, 3.0e-5, 4.0e-5]
analysis:
  kind: accuracy
  collisions: results/accuracy-collisions
