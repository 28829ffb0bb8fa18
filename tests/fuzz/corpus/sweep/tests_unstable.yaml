# Failure isolation: the middle time step is far beyond the stable one, so the stability guard
# stops that run; the other two finish.
name: unstable
scene: ../scenes/small.yaml
seed: 7
set:
  material.gamma_n: 5000
vary:
  integrator.dt: [2.0e-5, 4.0e-4, 1.0e-5]
