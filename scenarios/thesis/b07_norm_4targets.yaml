# Thesis chapter 4 reproduction: b07-norm-4-targets.
# Used by:
#   - Fig. 4.5b (distance norm, 4 targets), section 4.8.2
#   - Table 4.4 row Norm (258 iterations, 1.139 s), section 4.8.4
# Parameters: row B7 of docs/formulation.md ("Reference scenarios"), exactly.
# In words: minimise the summed distance norm to the targets (thesis eq. 3.12 / 4.3) for four
#   targets on the 2x2 grid {100, 150} x {100, 150} m (target set T4), named t<i><j> with i the
#   north index and j the east index, listed north-major: t00 (100,100), t01 (100,150), t10
#   (150,100), t11 (150,150); 60 segments of 1.0 s (60 s horizon, 61 nodes); weights W_T = 10
#   (targets), W_a = 100 (acceleration), W_r = 1 (bank). Start at the origin at the stall speed
#   11.2 m/s, heading 1.0 rad (roughly north-east, thesis 4.4); thesis Table 3.1 bounds (speed
#   11.2..26.8 m/s, acceleration -3..3 m/s^2, bank -30..30 deg); exact Hessian, Ipopt defaults
#   (tol 1e-8), max_iter 3000; straight-flight RK4 initial point with zero inputs (thesis 3.9).
# No uncertainty states are modelled (K = 0): the objective uses the distances only.
# Weights: Tables 4.3 / 4.4 list none; as in docs/formulation.md, the "typical" weights of section
#   4.8.3 for this objective.
# Thesis result: much closer to visiting all targets than with 2 targets, but not a perfect
#   result.
# Run:  iceplan solve scenarios/thesis/b07_norm_4targets.yaml   (writes out/thesis/b07_norm_4targets)
name: b07-norm-4-targets
horizon:
  segments: 60
  segment_length_s: 1.0
  mesh: uniform  # the thesis's grid: B1-B15 as published (docs/formulation.md)
uav:
  start: {north_m: 0.0, east_m: 0.0, speed_mps: 11.2, heading_rad: 1.0}
  bounds:                          # thesis Table 3.1
    speed_mps: [11.2, 26.8]
    accel_mps2: [-3.0, 3.0]
    bank_deg: [-30.0, 30.0]
targets:
  - {name: t00, north_m: 100.0, east_m: 100.0}
  - {name: t01, north_m: 100.0, east_m: 150.0}
  - {name: t10, north_m: 150.0, east_m: 100.0}
  - {name: t11, north_m: 150.0, east_m: 150.0}
objective:
  kind: norm
  weights: {target: 10.0, accel: 100.0, bank: 1.0}
solver:
  hessian: exact
  tol: 1.0e-8
  max_iter: 3000
  scaling: none             # pinned to the thesis's settings (with coarse_to_fine),
  coarse_to_fine: false     # whatever the default (docs/solver.md)
  uncertainty_nonnegative: false  # the thesis bounded no U (docs/formulation.md)
  target_windows: false  # every target in every stage, as the thesis
  ipopt: {}
initial_guess: straight
output: out/thesis/b07_norm_4targets
