# Thesis chapter 4 reproduction: fig4-4c-exponential-2-targets.
# Used by:
#   - Fig. 4.4c (exponential distance, 2 targets), section 4.8.1 (no table row)
# Parameters: not a docs/formulation.md B row (a figure without a table row); common values as in the
#   B rows.
# In words: minimise the summed negative exponential of the distance, -exp(-k rho) (thesis eq.
#   3.16 / 4.4) for two targets, berg-a at (100, 100) m and berg-b at (100, 150) m (target set
#   T2, thesis 4.9.2); 60 segments of 1.0 s (60 s horizon, 61 nodes); weights W_T = 100
#   (targets), W_a = 1 (acceleration), W_r = 1 (bank); exponential k = 0.007 for every target.
#   Start at the origin at the stall speed 11.2 m/s, heading 1.0 rad (roughly north-east, thesis
#   4.4); thesis Table 3.1 bounds (speed 11.2..26.8 m/s, acceleration -3..3 m/s^2, bank -30..30
#   deg); exact Hessian, Ipopt defaults (tol 1e-8), max_iter 3000; straight-flight RK4 initial
#   point with zero inputs (thesis 3.9).
# No uncertainty states are modelled (K = 0): the objective uses the distances only.
# Thesis result: flies first towards the second target, then directly above one target (the
#   'southernmost') twice; only one of the two targets is overflown.
# Chosen here (the thesis is silent for Fig. 4.4): 60 segments of 1.0 s, as in the 4-target runs
#   of the same section (Fig. 4.5 / Table 4.4), so Fig. 4.4 and Fig. 4.5 differ only in the
#   target set; the weights are the thesis's "typical" ones of section 4.8.3 for this objective,
#   the same as in the 4-target file; targets T2 as in section 4.9.2. Exact Hessian. k = 0.007
#   for both targets (section 4.8.3: all targets were given the same W_T and k). 4-target
#   counterpart: b08_exponential_4targets.yaml.
# Run:  iceplan solve scenarios/thesis/fig4_4c_exponential_2targets.yaml   (writes out/thesis/fig4_4c_exponential_2targets)
name: fig4-4c-exponential-2-targets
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
  kind: exponential
  weights: {target: 100.0, accel: 1.0, bank: 1.0}
  exponential_k: 0.007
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
output: out/thesis/fig4_4c_exponential_2targets
