# tests/study/ci_transitions.yaml: bands for the CI transition check (ctest transitions.ci).
# Regenerate (from a clean commit: the reference's git revision below must not be -dirty):
#   build/study run sweeps/ci-transitions-reference.yaml && build/study analyze
#   results/ci-transitions-reference && build/tests/study/check_transitions derive
#   results/ci-transitions-reference/analysis 2.449 (FACTOR = sqrt(6/3 seeds x 300/100 cycles))
# Acceptance bands for the CI transition check, derived by
#   check_transitions derive results/ci-transitions-reference/analysis 2.449
# from the reference study (sweep 'ci-transitions-reference', git 32644f682a84). FACTOR = expected ratio of the CI study's
# standard errors to the reference's. Regimes only where the reference is decisive
# (|indicator| > 3 FACTOR max(se_ref, median se_ref)); transition bands: estimate +- (3 FACTOR x 16-84 % half-width
# + grid half-spacing) in ln gamma_n.
transitions:
  # Decided by significance since the statistics of issue 13: with 3 seeds (t, 2 dof) the CI
  # study leaves these undetermined ("gamma_1 < 1233", "gamma_2 < 1233"), which is "not
  # located" as the reference (6 seeds) says; the derive step now prints this list for them.
  gamma_1_columns: {status: [absent, undetermined]} # reference: located in 0 of the resamples
  gamma_2_columns: {status: [absent, undetermined]} # reference: located in 0 of the resamples
  gamma_1_pattern: {status: located, band: [2804, 2.698e+04]} # reference 8697 [7779, 1e+04]
  gamma_2_pattern: {status: absent} # reference: located in 0 of the resamples
regimes:
# se floors (median over gamma_n): D 0.0036, S 0.01
  - {gamma_n: 10000, bulk: present, surface: absent} # reference D = -0.059 +- 0.0043, S = -0.099 +- 0.0046
  - {gamma_n: 6579.332, bulk: present, surface: absent} # reference D = -0.0528 +- 0.0049, S = -0.0851 +- 0.0037
  - {gamma_n: 4328.761, bulk: any, surface: any} # reference D = -0.0339 +- 0.0051, S = -0.0693 +- 0.0096
  - {gamma_n: 2848.036, bulk: present, surface: any} # reference D = -0.0285 +- 0.0028, S = -0.0587 +- 0.0036
  - {gamma_n: 1873.817, bulk: present, surface: any} # reference D = -0.0313 +- 0.0036, S = -0.0682 +- 0.014
  - {gamma_n: 1232.847, bulk: any, surface: any} # reference D = -0.0273 +- 0.0038, S = -0.0551 +- 0.01
  - {gamma_n: 811.1308, bulk: any, surface: any} # reference D = -0.0203 +- 0.0031, S = -0.0554 +- 0.012
  - {gamma_n: 533.6699, bulk: any, surface: any} # reference D = -0.0173 +- 0.004, S = -0.0552 +- 0.0091
  - {gamma_n: 351.1192, bulk: any, surface: any} # reference D = -0.0167 +- 0.001, S = -0.074 +- 0.015
  - {gamma_n: 231.013, bulk: any, surface: any} # reference D = -0.0155 +- 0.0023, S = -0.0708 +- 0.014
  - {gamma_n: 151.9911, bulk: any, surface: any} # reference D = -0.0115 +- 0.0024, S = -0.0535 +- 0.0074
  - {gamma_n: 100, bulk: any, surface: any} # reference D = -0.013 +- 0.0018, S = -0.0647 +- 0.017
# values: [reference mean, sigma], sigma = sqrt(1 + FACTOR^2) max(se_ref, floor); floors (median over gamma_n): D 0.0036 S 0.01 psi_ccw_max 0.024 x |mean| psi_cw_max 0.023 x |mean| kinetic 0.029 x |mean| diss_normal 0.024 x |mean| diss_tangential 0.026 x |mean|
alpha: 0.001
values:
  - {gamma_n: 10000, D: [-0.059031, 0.0115], S: [-0.099037, 0.027], psi_ccw_max: [12.4342, 1.12], psi_cw_max: [2.67004, 0.342], kinetic: [6.48436e+06, 5.01e+05], diss_normal: [1.81535e+07, 1.21e+06], diss_tangential: [2.84824e+07, 1.97e+06]}
  - {gamma_n: 6579.3322, D: [-0.0528006, 0.013], S: [-0.0851201, 0.027], psi_ccw_max: [12.1658, 0.761], psi_cw_max: [3.00607, 0.41], kinetic: [7.1257e+06, 5.9e+05], diss_normal: [1.676e+07, 1.05e+06], diss_tangential: [3.12548e+07, 2.14e+06]}
  - {gamma_n: 4328.7613, D: [-0.0338777, 0.0135], S: [-0.0692858, 0.027], psi_ccw_max: [12.9385, 0.81], psi_cw_max: [4.17199, 0.544], kinetic: [7.87792e+06, 6.09e+05], diss_normal: [1.42816e+07, 8.91e+05], diss_tangential: [3.20392e+07, 2.19e+06]}
  - {gamma_n: 2848.0359, D: [-0.0284936, 0.00959], S: [-0.0587412, 0.027], psi_ccw_max: [13.2975, 0.832], psi_cw_max: [4.89968, 0.303], kinetic: [9.72116e+06, 7.52e+05], diss_normal: [1.23137e+07, 8.07e+05], diss_tangential: [3.55258e+07, 2.74e+06]}
  - {gamma_n: 1873.8174, D: [-0.0312594, 0.00959], S: [-0.0681954, 0.036], psi_ccw_max: [13.641, 0.854], psi_cw_max: [5.62733, 0.348], kinetic: [1.21018e+07, 1.09e+06], diss_normal: [1.02098e+07, 7.01e+05], diss_tangential: [3.83335e+07, 3.1e+06]}
  - {gamma_n: 1232.8467, D: [-0.0272643, 0.0101], S: [-0.0550621, 0.027], psi_ccw_max: [14.693, 0.919], psi_cw_max: [6.04294, 0.512], kinetic: [1.46633e+07, 1.13e+06], diss_normal: [8.12863e+06, 5.07e+05], diss_tangential: [4.18306e+07, 3.22e+06]}
  - {gamma_n: 811.13083, D: [-0.0203064, 0.00959], S: [-0.0553916, 0.0321], psi_ccw_max: [14.7973, 1.06], psi_cw_max: [6.38771, 0.395], kinetic: [1.65893e+07, 1.28e+06], diss_normal: [5.98352e+06, 3.73e+05], diss_tangential: [4.20856e+07, 2.88e+06]}
  - {gamma_n: 533.66992, D: [-0.0172632, 0.0104], S: [-0.0551781, 0.027], psi_ccw_max: [14.7099, 0.921], psi_cw_max: [6.41289, 0.408], kinetic: [2.09053e+07, 2.76e+06], diss_normal: [4.6385e+06, 3.72e+05], diss_tangential: [4.56052e+07, 3.68e+06]}
  - {gamma_n: 351.11917, D: [-0.0167222, 0.00959], S: [-0.0739653, 0.0391], psi_ccw_max: [14.812, 0.927], psi_cw_max: [6.6277, 0.41], kinetic: [2.33811e+07, 1.81e+06], diss_normal: [3.34619e+06, 2.09e+05], diss_tangential: [4.75256e+07, 3.25e+06]}
  - {gamma_n: 231.01297, D: [-0.015474, 0.00959], S: [-0.0707942, 0.0376], psi_ccw_max: [14.7318, 0.98], psi_cw_max: [6.69212, 0.413], kinetic: [2.57412e+07, 2.28e+06], diss_normal: [2.34493e+06, 1.68e+05], diss_tangential: [4.71436e+07, 3.23e+06]}
  - {gamma_n: 151.99111, D: [-0.0114835, 0.00959], S: [-0.053479, 0.027], psi_ccw_max: [14.6661, 0.92], psi_cw_max: [7.0194, 0.434], kinetic: [2.90452e+07, 2.25e+06], diss_normal: [1.69451e+06, 1.06e+05], diss_tangential: [4.81938e+07, 3.3e+06]}
  - {gamma_n: 100, D: [-0.0130434, 0.00959], S: [-0.0646642, 0.0448], psi_ccw_max: [15.0923, 0.999], psi_cw_max: [7.01085, 0.433], kinetic: [2.84912e+07, 2.49e+06], diss_normal: [1.09934e+06, 6.86e+04], diss_tangential: [4.82013e+07, 3.3e+06]}
trend: {indicator: D, high: [10000, 6579.332, 4328.761], low: [100, 151.9911, 231.013]}
