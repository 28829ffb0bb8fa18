# The paper's Fig. 2 study (Saluena & Poeschel): the normal damping gamma_n (g/(cm s)) log-spaced
# over [50, 10000] in 30 points, 3 seeds each, on the paper's system (1000 grains, 50 + 200
# cycles): 90 runs. `study run sweeps/damping.yaml` from the repository root; schema in
# docs/studies.md. Runs that are done are skipped, so the command also resumes and extends it.
name: damping
scene: ../scenes/paper.yaml
seed: 2004
replicas: 3
output: results/damping
# Guard: at low gamma_n the few grains squeezed out of the bed (~2 % are above the walls at any
# time) are accelerated further between the shaken flat walls (Fermi acceleration, with eps -> 1)
# and collide at ~4000 cm/s, which compresses a contact to 1.5 R physically. The guard's largest
# limit, 2 R (impacts at ~5800 cm/s), keeps it for numerical failure (docs/validation.md, "Numerical findings that shaped the defaults").
set:
  guard.max_overlap_fraction: 2.0
vary:
  material.gamma_n: {logspace: [50, 10000, 30]}
