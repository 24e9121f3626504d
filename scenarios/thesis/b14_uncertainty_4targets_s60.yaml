# Thesis chapter 4 reproduction: b14-uncertainty-4-targets-S60.
# Used by:
#   - Fig. 4.8a (2x2 grid, minimising uncertainty), section 4.9.3
#   - Table 4.5 row 6 (60 segments, 2x2 grid: 243 iterations, 2.239 CPU s), section 4.9.6
# Parameters: row B14 of docs/formulation.md ("Reference scenarios"), exactly.
# In words: minimise the summed information uncertainty U of the targets (thesis eq. 4.5) for
#   four targets on the 2x2 grid {100, 150} x {100, 150} m (target set T4), named t<i><j> with i
#   the north index and j the east index, listed north-major: t00 (100,100), t01 (100,150), t10
#   (150,100), t11 (150,150); 60 segments of 1.0 s (60 s horizon, 61 nodes); weights W_T = 10
#   (targets), W_a = 1 (acceleration), W_r = 0.1 (bank); uncertainty model dU/dt = U (alpha - b
#   exp(-k rho)) + gamma with alpha = 0, b = 5, k = 0.02, gamma = 100, U(0) = 100 for every
#   target. Start at the origin at the stall speed 11.2 m/s, heading 1.0 rad (roughly north-
#   east, thesis 4.4); thesis Table 3.1 bounds (speed 11.2..26.8 m/s, acceleration -3..3 m/s^2,
#   bank -30..30 deg); exact Hessian, Ipopt defaults (tol 1e-8), max_iter 3000; straight-flight
#   RK4 initial point with zero inputs (thesis 3.9).
# Thesis result: a "sideways figure 8" where every target is closely flown by at least twice;
#   ends at the south-eastern target, visited three times.
# Fig. 4.8a is mapped to B14 (60 segments), not B13 (30 segments): the thesis does not give S
#   for the figure, but visiting all four targets at least twice and one three times does not
#   fit in 30 s at these speeds.
# Run:  iceplan solve scenarios/thesis/b14_uncertainty_4targets_s60.yaml   (writes out/thesis/b14_uncertainty_4targets_s60)
name: b14-uncertainty-4-targets-S60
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
uncertainty:                       # dU/dt = U (alpha - b exp(-k dist)) + gamma
  alpha: 0.0
  b: 5.0
  k: 0.02
  gamma: 100.0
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
output: out/thesis/b14_uncertainty_4targets_s60
