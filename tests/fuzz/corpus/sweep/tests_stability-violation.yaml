# A stability study that must fail its check (tests/study/stability.sh): a dt: auto run whose
# overlap guard is set so tight (0.001 of a radius) that settling grains trip it; `study analyze`
# must report the violation (a dt: auto run that did not complete) and exit 1.
name: stability-violation
scene: ../scenes/small.yaml
seed: 56
set:
  integrator.dt: auto
  guard.max_overlap_fraction: 0.001
analysis:
  kind: stability
