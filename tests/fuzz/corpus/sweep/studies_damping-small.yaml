# damping.yaml on the small scene (150 grains, 3 + 6 cycles, about 1 s a run): the same 30
# gamma_n points x 3 seeds, about 30 s on two cores (--jobs 2), for CI and quick looks.
name: damping-small
scene: ../scenes/small.yaml
seed: 2004
replicas: 3
output: results/damping-small
vary:
  material.gamma_n: {logspace: [50, 10000, 30]}
