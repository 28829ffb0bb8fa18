# The stability study in brief (tests/study/stability.sh): on studies/scenes/stability.yaml one
# dt: auto run (must complete and close its ledger), Verlet at 4x its stable step (the energy
# guard stops it after cycle 1) and Gear-6 at gamma_n = 1e6 with dt = 1e-5 s (34x its damping
# limit: grains shot off, the overlap guard stops it during the first cycle).
name: stability-mini
scene: ../../../studies/scenes/stability.yaml
seed: 55
zip:
  - integrator.scheme: [verlet, verlet, gear6]
    integrator.dt: [auto, 2.75e-4, 1.0e-5]
    material.gamma_n: [1.0e3, 1.0e3, 1.0e6]
analysis:
  kind: stability
