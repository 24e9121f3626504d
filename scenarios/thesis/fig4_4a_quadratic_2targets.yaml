# Thesis chapter 4 reproduction: fig4-4a-quadratic-2-targets.
# Used by:
#   - Fig. 4.4a (quadratic distance, 2 targets), section 4.8.1 (no table row)
# Parameters: not a docs/formulation.md B row (a figure without a table row); common values as in the
#   B rows.
# In words: minimise the summed squared distance to the targets (thesis eq. 3.11 / 4.1-4.2) for
#   two targets, berg-a at (100, 100) m and berg-b at (100, 150) m (target set T2, thesis
#   4.9.2); 60 segments of 1.0 s (60 s horizon, 61 nodes); weights W_T = 10 (targets), W_a = 120
#   (acceleration), W_r = 5 (bank). Start at the origin at the stall speed 11.2 m/s, heading 1.0
#   rad (roughly north-east, thesis 4.4); thesis Table 3.1 bounds (speed 11.2..26.8 m/s,
#   acceleration -3..3 m/s^2, bank -30..30 deg); exact Hessian, Ipopt defaults (tol 1e-8),
#   max_iter 3000; straight-flight RK4 initial point with zero inputs (thesis 3.9).
# No uncertainty states are modelled (K = 0): the objective uses the distances only.
# Thesis result: a "figure 8" that circles around the targets instead of passing directly above
#   them.
# Chosen here (the thesis is silent for Fig. 4.4): 60 segments of 1.0 s, as in the 4-target runs
#   of the same section (Fig. 4.5 / Table 4.4), so Fig. 4.4 and Fig. 4.5 differ only in the
#   target set; the weights are the thesis's "typical" ones of section 4.8.3 for this objective,
#   the same as in the 4-target file; targets T2 as in section 4.9.2. Exact Hessian. 4-target
#   counterpart: b06_quadratic_4targets_exact.yaml.
# Run:  iceplan solve scenarios/thesis/fig4_4a_quadratic_2targets.yaml   (writes out/thesis/fig4_4a_quadratic_2targets)
name: fig4-4a-quadratic-2-targets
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
  - {name: berg-a, north_m: 100.0, east_m: 100.0}
  - {name: berg-b, north_m: 100.0, east_m: 150.0}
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
output: out/thesis/fig4_4a_quadratic_2targets
