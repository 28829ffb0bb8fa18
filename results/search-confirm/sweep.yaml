# Confirming the search (issue 13, part 3): the four points of sweeps/search.yaml closest to the
# paper's sequence by the wall flow, those whose wall-column flow was down at gamma_n = 1e4 and
# 2000 and up at 200 and 50 in their single runs (search points 5, 13, 22, 30: results/search,
# sequence.csv), each a variant with the values its design row gave (the coupled factors written
# out: wall radii 0.6 s and 1.4 s cm for wall_size s, amplitude 4 d^2 cm and frequency 10 / d Hz
# for drive_speed d), at five gamma_n, 3 seeds, 15 + 60 cycles as search.yaml: 60 runs.
# `study analyze results/search-confirm` gives S, D, the wall-column flow and the regime per
# (variant, gamma_n) with seed errors (docs/results.md, "The search").
name: search-confirm
scene: ../scenes/paper.yaml
seed: 9013
replicas: 3
output: results/search-confirm
set:
  schedule.transient_cycles: 15
  schedule.averaged_cycles: 60
  guard.max_overlap_fraction: 2.0 # as sweeps/damping.yaml
vary:
  material.gamma_n: [1.0e4, 2000, 500, 200, 50]
variants:
  - name: search point 5
    set:
      container.width: 84
      material.tangential: haff_werner_paper_slip
      material.mu: 0.275
      container.material.mu: 0.625
      material.gamma_s: 276.079539668
      container.wall_radii.min: 0.57264110474
      container.wall_radii.max: 1.33616257773
      container.bottom: flat
      material.wall_meff: pair
      drive.amplitude: 4.66169189085
      drive.frequency: 9.26313967604
  - name: search point 13
    set:
      container.width: 83
      material.tangential: haff_werner_paper_slip
      material.mu: 0.4625
      container.material.mu: 0.0625
      material.gamma_s: 1266.44273027
      container.wall_radii.min: 0.543805564842
      container.wall_radii.max: 1.2688796513
      container.bottom: flat
      material.wall_meff: grain
      drive.amplitude: 4.27479031207
      drive.frequency: 9.67325390667
  - name: search point 22
    set:
      container.width: 81.5
      material.tangential: cundall_strack
      material.mu: 0.63125
      container.material.mu: 0.03125
      material.gamma_s: 300.460284401
      container.wall_radii.min: 0.935517244542
      container.wall_radii.max: 2.1828735706
      container.bottom: particles
      material.wall_meff: pair
      drive.amplitude: 4.86808262337
      drive.frequency: 9.06464969419
  - name: search point 30
    set:
      container.width: 78.5
      material.tangential: haff_werner
      material.mu: 0.74375
      container.material.mu: 0.71875
      material.gamma_s: 1378.28302442
      container.wall_radii.min: 0.80118937839
      container.wall_radii.max: 1.86944188291
      container.bottom: particles
      material.wall_meff: grain
      drive.amplitude: 4.46405144829
      drive.frequency: 9.46597602253
analysis:
  kind: sensitivity
