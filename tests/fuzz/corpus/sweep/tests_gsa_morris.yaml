# The end-to-end test of `study analyze` kind sensitivity-global (tests/study/gsa_study.sh): a
# Morris screening of three model factors (4 trajectories of 4 points) crossed with two gamma_n
# values on the tiny scene, analysed by the analysis block below.
name: gsa_morris
scene: ../scenes/small.yaml
seed: 7
vary:
  material.gamma_n: [1000, 100]
sample:
  method: morris
  count: 4
  levels: 4
  factors:
    material.mu: {uniform: [0.2, 0.8]}
    material.gamma_s: {loguniform: [100, 3000]}
    material.tangential: {choice: [haff_werner, cundall_strack]}
analysis:
  kind: sensitivity-global
  responses: [S, D, uy_wall, surface, regime, diss_normal, /provenance@wall_seconds,
              "/observables/energy/residual[-1]"]
  bootstrap: {count: 200, seed: 3}
