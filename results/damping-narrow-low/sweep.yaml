# Below the paper's range (issue 13, beyond the paper): does the 75 cm box's bulk cell, which
# weakens to 30 % of its strength between gamma_n = 1e4 and 50 but does not vanish there
# (sweeps/damping-narrow.yaml, docs/results.md), vanish at still weaker damping? The same box,
# scene and schedule as damping-narrow.yaml (50 + 200 cycles), 6 gamma_n log-spaced over [5, 50]
# (restitution up to about 0.99), 6 seeds: 36 runs. `study analyze results/damping-narrow-low`.
name: damping-narrow-low
scene: ../scenes/paper.yaml
seed: 2005
replicas: 6
output: results/damping-narrow-low
set:
  container.width: 75
  guard.max_overlap_fraction: 2.0 # as sweeps/damping.yaml
vary:
  material.gamma_n: {logspace: [5, 50, 6]}
