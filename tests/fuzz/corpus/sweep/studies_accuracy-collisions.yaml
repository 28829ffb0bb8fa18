# Issue 5, collision-level accuracy: one head-on collision per run (scene `probe.kind: collision`,
# no gravity, no friction, approach speed 2 pi A f = 251 cm/s) against the exact collision ODE, for
# both integrators x 9 time steps from 1e-6 to 1e-4 s x 5 gamma_n x 4 radius pairs x pair/wall:
# 720 runs, about a minute. `study analyze results/accuracy-collisions` tabulates the restitution
# and contact-time errors, fits the observed convergence orders and plots them (docs/validation.md, "Accuracy and cost"). The material (y_eff = 1e8, density 2) and clamping are the paper scene's.
name: accuracy-collisions
scene: ../scenes/paper.yaml
seed: 5002
replicas: 1
output: results/accuracy-collisions
set:
  probe.kind: collision
vary:
  integrator.scheme: [gear6, verlet]
  integrator.dt: [1.0e-6, 2.5e-6, 5.0e-6, 1.0e-5, 2.0e-5, 3.0e-5, 4.0e-5, 6.0e-5, 1.0e-4]
  material.gamma_n: [50, 200, 1000, 2000, 10000]
  probe.wall: [false, true]
zip:
  - probe.r1: [0.6, 1.0, 1.4, 0.6]
    probe.r2: [0.6, 1.0, 1.4, 1.4]
