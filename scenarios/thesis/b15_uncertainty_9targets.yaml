# Thesis chapter 4 reproduction: b15-uncertainty-9-targets.
# Used by:
#   - Fig. 4.8b (3x3 grid, minimising uncertainty), section 4.9.3
#   - Table 4.5 row 7 (60 segments, 3x3 grid: 332 iterations, 6.642 CPU s), section 4.9.6
# Parameters: row B15 of docs/formulation.md ("Reference scenarios"), exactly.
# In words: minimise the summed information uncertainty U of the targets (thesis eq. 4.5) for
#   nine targets on the 3x3 grid {100, 150, 200} x {100, 150, 200} m (target set T9), named
#   t<i><j> with i the north index and j the east index, listed north-major: t00 (100,100), t01
#   (100,150), t02 (100,200), t10 (150,100), ..., t22 (200,200); 60 segments of 1.0 s (60 s
#   horizon, 61 nodes); weights W_T = 10 (targets), W_a = 1 (acceleration), W_r = 0.1 (bank);
#   uncertainty model dU/dt = U (alpha - b exp(-k rho)) + gamma with alpha = 0, b = 5, k = 0.03,
#   gamma = 150, U(0) = 100 for every target. Start at the origin at the stall speed 11.2 m/s,
#   heading 1.0 rad (roughly north-east, thesis 4.4); thesis Table 3.1 bounds (speed 11.2..26.8
#   m/s, acceleration -3..3 m/s^2, bank -30..30 deg); exact Hessian, Ipopt defaults (tol 1e-8),
#   max_iter 3000; straight-flight RK4 initial point with zero inputs (thesis 3.9).
# Thesis result: a "letter s" along the rows of targets without passing above them, then
#   circling the middle target; only the lower-left and middle targets are approached, the
#   lower-right not at all.
# Run:  iceplan solve scenarios/thesis/b15_uncertainty_9targets.yaml   (writes out/thesis/b15_uncertainty_9targets)
name: b15-uncertainty-9-targets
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
  - {name: t02, north_m: 100.0, east_m: 200.0}
  - {name: t10, north_m: 150.0, east_m: 100.0}
  - {name: t11, north_m: 150.0, east_m: 150.0}
  - {name: t12, north_m: 150.0, east_m: 200.0}
  - {name: t20, north_m: 200.0, east_m: 100.0}
  - {name: t21, north_m: 200.0, east_m: 150.0}
  - {name: t22, north_m: 200.0, east_m: 200.0}
uncertainty:                       # dU/dt = U (alpha - b exp(-k dist)) + gamma
  alpha: 0.0
  b: 5.0
  k: 0.03
  gamma: 150.0
  initial: 100.0
objective:
  kind: uncertainty
  weights: {target: 10.0, accel: 1.0, bank: 0.1}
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
output: out/thesis/b15_uncertainty_9targets
