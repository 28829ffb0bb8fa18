# Kill/resume, Ctrl-C, crash and concurrency tests: 4 gamma_n points x 3 replicas on the small
# scene with dt = 1e-5 s (`set`), about 1 s a run.
name: kill
scene: ../scenes/small.yaml
seed: 3
replicas: 3
set:
  integrator.dt: 1.0e-5
vary:
  material.gamma_n: {logspace: [100, 10000, 4]}
