# tests/study/ci_wall_flow.yaml: bands for the CI transition check (ctest transitions.ci_wall_flow):
# the regime boundaries of the damping axis that the model shows on a small system, the CI system
# in a 44 cm box (sweeps/ci-wall-flow.yaml, 6 seeds x 300 cycles): the wall-flow reversal, and the
# transitions of the seed-pooled flow (docs/analysis.md, "Transitions of the seed-pooled flow"):
# gamma_1_flow (the surface cell's G_s step centre) and gamma_2_flow_half (where the bulk cell's
# G_b crosses half-way between its extremes), with the statuses of the other transitions, the regimes, the trend and the values at every
# point. The seed-fraction rows (gamma_*_topology) are decided over the grid as one Holm family;
# 6 seeds over 8 grid values cannot decide a value, so they read undetermined (diagnostics).
# Regenerate (from a clean commit: the reference's git revision below must not be -dirty):
#   build/study run sweeps/ci-wall-flow-reference.yaml && build/study analyze
#   results/ci-wall-flow-reference && build/tests/study/check_transitions derive
#   results/ci-wall-flow-reference/analysis 1 (FACTOR = sqrt(6/6 seeds x 300/300 cycles))
# Acceptance bands for the CI transition check, derived by
#   check_transitions derive results/ci-wall-flow-reference/analysis 1
# from the reference study (sweep 'ci-wall-flow-reference', git 7c145408916c). FACTOR = expected ratio of the CI study's
# standard errors to the reference's. Regimes only where the reference is decisive
# (|indicator| > 3 FACTOR max(se_ref, median se_ref)); transition bands: estimate +- (3 FACTOR x 16-84 % half-width
# + grid half-spacing) in ln gamma_n.
transitions:
  gamma_1_columns: {status: [absent, undetermined]} # reference: absent, located in 0 of the resamples
  # gamma_2_columns: not asserted, the reference is not decisive (undetermined, located in 0.959 of the resamples)
  gamma_1_pattern: {status: absent} # reference: absent, located in 0 of the resamples
  gamma_2_pattern: {status: absent} # reference: absent, located in 0 of the resamples
  wall_flow: {status: located, band: [3614, 7727]} # reference 5284 [5014, 5601]
  gamma_1_topology: {status: [absent, undetermined]} # reference: undetermined, located in 0 of the resamples
  # gamma_2_topology: not asserted, the reference is not decisive (undetermined, located in 1 of the resamples)
  dominance_topology: {status: [absent, undetermined]} # reference: undetermined, located in 0.065 of the resamples
  gamma_1_flow: {status: located, band: [2825, 8362]} # reference 4861 [4290, 6160]
  # gamma_2_flow: not asserted. The reference locates it (3799 [3049, 5539]) in 0.919 of its
  # Monte Carlo refits, but those draw within the reference's own errors; an independent 6-seed
  # study differs by sqrt(2) as much, and on this 8-value grid G_b has no weak-damping plateau, so
  # its step centre runs off the grid (the CI seeds: undetermined, 6.8e4). gamma_2_flow_half reads
  # the same G_b without a step shape.
  gamma_2_flow_half: {status: located, band: [1680, 6104]} # reference 3202 [2553, 3925]
  dominance_flow: {status: [absent, undetermined]} # reference: absent (step fit)
  gamma_1_columns_fit: {status: [absent, undetermined]} # reference: absent (step fit)
  # gamma_2_columns_fit: not asserted, for the same reason (reference 4282 [3437, 6731], located
  # in 0.9 of the refits; the CI seeds: undetermined).
regimes:
# se floors (median over gamma_n): D 0.0019, S 0.011
  - {gamma_n: 10000, bulk: present, surface: absent} # reference D = -0.0375 +- 0.0031, S = -0.0893 +- 0.0046
  - {gamma_n: 6518.363, bulk: present, surface: absent} # reference D = -0.0312 +- 0.0039, S = -0.0722 +- 0.005
  - {gamma_n: 4248.906, bulk: present, surface: absent} # reference D = -0.0179 +- 0.0042, S = -0.0728 +- 0.0049
  - {gamma_n: 2769.591, bulk: present, surface: absent} # reference D = -0.0092 +- 0.0019, S = -0.0723 +- 0.0064
  - {gamma_n: 1805.32, bulk: any, surface: absent} # reference D = -0.00107 +- 0.0013, S = -0.0686 +- 0.016
  - {gamma_n: 1176.773, bulk: any, surface: absent} # reference D = 0.00203 +- 0.0016, S = -0.0576 +- 0.011
  - {gamma_n: 767.0637, bulk: absent, surface: absent} # reference D = 0.00782 +- 0.0011, S = -0.0601 +- 0.015
  - {gamma_n: 500, bulk: any, surface: absent} # reference D = 0.00559 +- 0.0012, S = -0.0501 +- 0.016
# values: [reference mean, sigma], sigma = sqrt(1 + FACTOR^2) max(se_ref, floor); floors (median over gamma_n): D 0.0019 S 0.011 psi_ccw_max 0.019 x |mean| psi_cw_max 0.031 x |mean| kinetic 0.028 x |mean| diss_normal 0.019 x |mean| diss_tangential 0.021 x |mean|
alpha: 0.001
values:
  - {gamma_n: 10000, D: [-0.0375366, 0.00438], S: [-0.0892958, 0.0153], psi_ccw_max: [10.676, 0.442], psi_cw_max: [3.39264, 0.149], kinetic: [5.27613e+06, 2.13e+05], diss_normal: [1.49743e+07, 4.08e+05], diss_tangential: [2.35115e+07, 6.85e+05]}
  - {gamma_n: 6518.3634, D: [-0.0311693, 0.0055], S: [-0.0721707, 0.0153], psi_ccw_max: [11.3026, 0.37], psi_cw_max: [4.0933, 0.239], kinetic: [6.14078e+06, 3e+05], diss_normal: [1.39943e+07, 4.56e+05], diss_tangential: [2.61801e+07, 1.04e+06]}
  - {gamma_n: 4248.9062, D: [-0.0178813, 0.00592], S: [-0.0727978, 0.0153], psi_ccw_max: [11.2221, 0.459], psi_cw_max: [4.9095, 0.249], kinetic: [6.96586e+06, 3.09e+05], diss_normal: [1.17818e+07, 4.03e+05], diss_tangential: [2.68261e+07, 1.1e+06]}
  - {gamma_n: 2769.5915, D: [-0.00919627, 0.00269], S: [-0.0722609, 0.0153], psi_ccw_max: [12.2734, 0.325], psi_cw_max: [5.70017, 0.25], kinetic: [8.68246e+06, 4.98e+05], diss_normal: [1.02283e+07, 4.11e+05], diss_tangential: [2.94399e+07, 1.41e+06]}
  - {gamma_n: 1805.3204, D: [-0.00107189, 0.00269], S: [-0.0685581, 0.0225], psi_ccw_max: [12.609, 0.334], psi_cw_max: [6.23084, 0.277], kinetic: [1.04172e+07, 4.2e+05], diss_normal: [8.14138e+06, 2.22e+05], diss_tangential: [3.11096e+07, 9.07e+05]}
  - {gamma_n: 1176.7734, D: [0.00202556, 0.00269], S: [-0.0576412, 0.0153], psi_ccw_max: [13.0603, 0.346], psi_cw_max: [6.73428, 0.295], kinetic: [1.27707e+07, 5.14e+05], diss_normal: [6.41013e+06, 1.75e+05], diss_tangential: [3.36795e+07, 9.81e+05]}
  - {gamma_n: 767.0637, D: [0.00781744, 0.00269], S: [-0.0601263, 0.021], psi_ccw_max: [13.4759, 0.357], psi_cw_max: [6.92343, 0.304], kinetic: [1.51903e+07, 6.12e+05], diss_normal: [4.74699e+06, 1.29e+05], diss_tangential: [3.41748e+07, 9.96e+05]}
  - {gamma_n: 500, D: [0.0055946, 0.00269], S: [-0.0501413, 0.0225], psi_ccw_max: [13.6637, 0.362], psi_cw_max: [7.37877, 0.324], kinetic: [1.77192e+07, 7.14e+05], diss_normal: [3.57184e+06, 9.74e+04], diss_tangential: [3.72353e+07, 1.09e+06]}
trend: {indicator: D, high: [10000, 6518.363, 4248.906], low: [500, 767.0637, 1176.773]}
