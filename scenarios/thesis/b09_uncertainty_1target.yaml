# Thesis chapter 4 reproduction: b09-uncertainty-1-target.
# Used by:
#   - Fig. 4.6a (path) and 4.6b (uncertainty), section 4.9.1
#   - Table 4.5 row 1 (30 segments, 1 target: 102 iterations, 0.366 CPU s), section 4.9.6
# Parameters: row B9 of docs/formulation.md ("Reference scenarios"), exactly.
# In words: minimise the summed information uncertainty U of the targets (thesis eq. 4.5) for
#   one target, berg-a at (north, east) = (100, 100) m (docs/formulation.md target set T1); 30 segments
#   of 1.0 s (30 s horizon, 31 nodes); weights W_T = 100 (targets), W_a = 10 (acceleration),
#   W_r = 1 (bank); uncertainty model dU/dt = U (alpha - b exp(-k rho)) + gamma with alpha = 0,
#   b = 5, k = 0.05, gamma = 100, U(0) = 100 for every target. Start at the origin at the stall
#   speed 11.2 m/s, heading 1.0 rad (roughly north-east, thesis 4.4); thesis Table 3.1 bounds
#   (speed 11.2..26.8 m/s, acceleration -3..3 m/s^2, bank -30..30 deg); exact Hessian, Ipopt
#   defaults (tol 1e-8), max_iter 3000; straight-flight RK4 initial point with zero inputs
#   (thesis 3.9).
# Thesis result: leads almost directly to the target, passes above it after about 10 s and
#   circles back to it.
# Run:  iceplan solve scenarios/thesis/b09_uncertainty_1target.yaml   (writes out/thesis/b09_uncertainty_1target)
name: b09-uncertainty-1-target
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
uncertainty:                       # dU/dt = U (alpha - b exp(-k dist)) + gamma
  alpha: 0.0
  b: 5.0
  k: 0.05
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
output: out/thesis/b09_uncertainty_1target
