# The end-to-end test of a rank design crossed with a grid axis (tests/study/gsa_study.sh): a
# Latin hypercube of two factors (6 points) at two gamma_n on the tiny scene; gamma_n must stay a
# grid axis (indices per gamma_n), not be taken for a third factor.
name: gsa_lhs
scene: tiny_scene.yaml
seed: 11
vary:
  material.gamma_n: [1000, 100]
sample:
  method: lhs
  count: 6
  factors:
    material.mu: {uniform: [0.2, 0.8]}
    material.gamma_s: {loguniform: [100, 3000]}
analysis:
  kind: sensitivity-global
  responses: [uy_wall, regime]
  bootstrap: {count: 100, seed: 5}
  figures: false
