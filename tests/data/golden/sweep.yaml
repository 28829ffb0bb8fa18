# The golden runs (tests/golden/golden.sh): every contact law of the registry (5 tangential laws x
# {elastic, damped with the attractive force clamped, damped unclamped} x {no rolling resistance,
# constant torque} = the 30 laws) with both integrators, on the short golden scene: 60 runs whose
# run files' digests are pinned in tests/data/golden/digests.txt.
name: golden
scene: scene.yaml
seed: 11
vary:
  material.rolling: [none, constant_torque]
  integrator.scheme: [verlet, gear6]
zip:
  # The paper's torque signs feed energy into the spins at a rate ~ gamma_s: with 1/20 of the
  # damping the bed does not blow up within the short run.
  - material.tangential: [none, haff_werner, haff_werner_paper, cundall_strack, haff_werner_paper_slip]
    material.gamma_s: [1000, 1000, 50, 1000, 1000]
  - material.gamma_n: [0, 1000, 1000]
    material.clamp: [zero, zero, none]
