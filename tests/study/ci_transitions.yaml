# tests/study/ci_transitions.yaml: bands for the CI transition check (ctest transitions.ci).
# Regenerate: build/study run sweeps/ci-transitions-reference.yaml && build/study analyze
#   results/ci-transitions-reference && build/tests/study/check_transitions derive
#   results/ci-transitions-reference/analysis 2.449 (FACTOR = sqrt(6/3 seeds x 300/100 cycles))
# Acceptance bands for the CI transition check, derived by
#   check_transitions derive results/ci-transitions-reference/analysis 2.449
# from the reference study (sweep 'ci-transitions-reference', git c1d9895c7280-dirty). FACTOR = expected ratio of the CI study's
# standard errors to the reference's. Regimes only where the reference is decisive
# (|indicator| > 3 FACTOR max(se_ref, median se_ref)); transition bands: estimate +- (3 FACTOR x 16-84 % half-width
# + grid half-spacing) in ln gamma_n.
transitions:
  gamma_1_pattern: {status: located, band: [2804, 2.698e+04]} # reference 8697 [7779, 1e+04]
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
trend: {indicator: D, high: [10000, 6579.332, 4328.761], low: [100, 151.9911, 231.013]}
