# Thesis chapter 4 reproduction: b01-quadratic-1-target-T0.5.
# Used by:
#   - Fig. 4.3a (optimal and RK4-simulated path, T = 0.5 s), section 4.5
#   - Table 4.2 row S = 30, T = 0.5 (145 iterations, 0.421 CPU s), section 4.5.2
# Parameters: row B1 of docs/formulation.md ("Reference scenarios"), exactly.
# In words: minimise the summed squared distance to the targets (thesis eq. 3.11 / 4.1-4.2) for
#   one target, berg-a at (north, east) = (100, 100) m (docs/formulation.md target set T1); 30 segments
#   of 0.5 s (15 s horizon, 31 nodes); weights W_T = 10 (targets), W_a = 120 (acceleration),
#   W_r = 5 (bank). Start at the origin at the stall speed 11.2 m/s, heading 1.0 rad (roughly
#   north-east, thesis 4.4); thesis Table 3.1 bounds (speed 11.2..26.8 m/s, acceleration -3..3
#   m/s^2, bank -30..30 deg); exact Hessian, Ipopt defaults (tol 1e-8), max_iter 3000; straight-
#   flight RK4 initial point with zero inputs (thesis 3.9).
# No uncertainty states are modelled (K = 0): the objective uses the distances only.
# Weights: thesis Table 4.1 (W_T = 10, W_a = 120, W_r = 5).
# Thesis result: the simulated (RK4) path runs close to the optimal path; deviation about 1-2 m
#   at the final node.
# Run:  iceplan solve scenarios/thesis/b01_quadratic_1target_t05.yaml   (writes out/thesis/b01_quadratic_1target_t05)
name: b01-quadratic-1-target-T0.5
horizon:
  segments: 30
  segment_length_s: 0.5
  mesh: uniform  # the thesis's grid: B1-B15 as published (docs/formulation.md)
uav:
  start: {north_m: 0.0, east_m: 0.0, speed_mps: 11.2, heading_rad: 1.0}
  bounds:                          # thesis Table 3.1
    speed_mps: [11.2, 26.8]
    accel_mps2: [-3.0, 3.0]
    bank_deg: [-30.0, 30.0]
targets:
  - {name: berg-a, north_m: 100.0, east_m: 100.0}
objective:
  kind: quadratic
  weights: {target: 10.0, accel: 120.0, bank: 5.0}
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
output: out/thesis/b01_quadratic_1target_t05
