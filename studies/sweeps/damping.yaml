# The paper's Fig. 2 study (Saluena & Poeschel): the normal damping gamma_n (g/(cm s)) log-spaced
# over [50, 10000] in 30 points, 3 seeds each, on the paper's system (1000 grains, 50 + 200
# cycles): 90 runs. `study run sweeps/damping.yaml` from the repository root; schema in
# README, "Study runner". Runs that are done are skipped, so the command also resumes and extends it.
name: damping
scene: ../scenes/paper.yaml
seed: 2004
replicas: 3
output: results/damping
vary:
  material.gamma_n: {logspace: [50, 10000, 30]}
