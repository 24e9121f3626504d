# Thesis chapter 4 reproduction: b11-uncertainty-2-targets-k0.02.
# Used by:
#   - Table 4.5 row 3 (30 segments, 2 targets, k = 0.02: 247 iterations, 1.047 CPU s), section
#     4.9.6 (no figure)
# Parameters: row B11 of docs/formulation.md ("Reference scenarios"), exactly.
# In words: minimise the summed information uncertainty U of the targets (thesis eq. 4.5) for
#   two targets, berg-a at (100, 100) m and berg-b at (100, 150) m (target set T2, thesis
#   4.9.2); 30 segments of 1.0 s (30 s horizon, 31 nodes); weights W_T = 100 (targets), W_a = 10
#   (acceleration), W_r = 1 (bank); uncertainty model dU/dt = U (alpha - b exp(-k rho)) + gamma
#   with alpha = 0, b = 5, k = 0.02, gamma = 100, U(0) = 100 for every target. Start at the
#   origin at the stall speed 11.2 m/s, heading 1.0 rad (roughly north-east, thesis 4.4); thesis
#   Table 3.1 bounds (speed 11.2..26.8 m/s, acceleration -3..3 m/s^2, bank -30..30 deg); exact
#   Hessian, Ipopt defaults (tol 1e-8), max_iter 3000; straight-flight RK4 initial point with
#   zero inputs (thesis 3.9).
# Thesis result: no figure; changing only k from 0.03 to 0.02 added 0.4 CPU s.
# Run:  iceplan solve scenarios/thesis/b11_uncertainty_2targets_k002.yaml   (writes out/thesis/b11_uncertainty_2targets_k002)
name: b11-uncertainty-2-targets-k0.02
horizon:
  segments: 30
  segment_length_s: 1.0
  mesh: uniform  # the thesis's grid: B1-B15 as published (docs/formulation.md)
uav:
  start: {north_m: 0.0, east_m: 0.0, speed_mps: 11.2, heading_rad: 1.0}
  bounds:                          # thesis Table 3.1
    speed_mps: [11.2, 26.8]
    accel_mps2: [-3.0, 3.0]
    bank_deg: [-30.0, 30.0]
targets:
  - {name: berg-a, north_m: 100.0, east_m: 100.0}
  - {name: berg-b, north_m: 100.0, east_m: 150.0}
uncertainty:                       # dU/dt = U (alpha - b exp(-k dist)) + gamma
  alpha: 0.0
  b: 5.0
  k: 0.02
  gamma: 100.0
  initial: 100.0
objective:
  kind: uncertainty
  weights: {target: 100.0, accel: 10.0, bank: 1.0}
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
output: out/thesis/b11_uncertainty_2targets_k002
