# Thesis chapter 4 reproduction: mpc-hotstart (hot start against cold start).
# Used by:
#   - Fig. 4.12, section 4.11: iterations and solve time per MPC step, cold against warm
# In words: the wind scenario of Fig. 4.11 (mpc_wind.yaml: two stationary targets, 5 m/s wind
#   from the north unknown to the planner, re-planning every 2 s over a 30 s flight),
#   the uncertainty objective with Fig. 4.7's parameters (alpha = 0, b = 5, k = 0.05,
#   gamma = 100, U(0) = 100; W_T = 100, W_a = 10, W_r = 1) and a 30-segment horizon of 1.0 s
#   (thesis 4.10: "two targets and the uncertainty models ... 30 segments long horizon, with a
#   segment length of 1 second"); start (0, 0), 11.2 m/s, heading 1.0 rad; Table 3.1 bounds.
#   Hot start on; every hot-started step is also solved cold from the same state when run
#   with --compare-cold (the cold twin is logged in mpc_log.csv, not flown). 1 s CPU budget.
# Thesis result: with hot start the solve time fell from about 1 s to 0.17 s over the first
#   four steps; after the fifth the hot start point was 1e22 infeasible (the start node's
#   uncertainty states were not updated with the position) and the controller crashed. Here the
#   start point is the plant's state, uncertainty included, so it is consistent by construction.
# Run:  iceplan mpc scenarios/thesis/mpc_hotstart.yaml --compare-cold   (writes out/thesis/mpc_hotstart)
name: mpc-hotstart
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
wind: {north_mps: -5.0, east_mps: 0.0}   # 5 m/s from the north
planner: {targets: stationary, wind: none}
mpc:
  duration_s: 30.0
  replan_every_s: 2.0
  target_update_every_s: 2.0
  warm_start: true
  max_cpu_time_s: 1.0
output: out/thesis/mpc_hotstart
