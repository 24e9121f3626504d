# Thesis chapter 4 reproduction: mpc-targets-1s (online planning, drifting targets).
# Used by:
#   - Fig. 4.9a (first plan against the flown path, with the targets' tracks) and Fig. 4.9b
#     (distance to each target against time), section 4.10.2
# In words: two drifting icebergs, berg-a from (100, 100) m and berg-b from (100, 150) m, are
#   reported to the planner every second (their true position at that moment); the planner
#   re-plans on every report (every 1 s) and assumes the targets stationary (planner.targets:
#   stationary, as the thesis); no wind. 30 s flight,
#   the uncertainty objective with Fig. 4.7's parameters (alpha = 0, b = 5, k = 0.05,
#   gamma = 100, U(0) = 100; W_T = 100, W_a = 10, W_r = 1) and a 30-segment horizon of 1.0 s
#   (thesis 4.10: "two targets and the uncertainty models ... 30 segments long horizon, with a
#   segment length of 1 second"); start (0, 0), 11.2 m/s, heading 1.0 rad; Table 3.1 bounds.
#   Hot start on; 0.5 s CPU budget per solve (half the replan period).
# The thesis moves berg-a "2 meters north and 1 meter left" per update but calls the drift
#   "north-northeast at 2.26 m/s" twice; east (+1 m/s) is used here, as the direction it names.
# Thesis result: the flown path follows the first plan for about 8 s, then turns "indecisive"
#   between the targets; closest approach about 10 m to berg-a (t = 8 s) and 5 m to berg-b
#   (t = 13 s).
# Run:  iceplan mpc scenarios/thesis/mpc_targets_1s.yaml   (writes out/thesis/mpc_targets_1s)
name: mpc-targets-1s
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
  # berg-a: 2 m north and 1 m east per second (2.24 m/s; the thesis: "north-northeast at
  # 2.26 m/s"); berg-b: 2 m north and 2 m east per second (2.83 m/s, "northeast at 2.8 m/s").
  - {name: berg-a, north_m: 100.0, east_m: 100.0, drift_north_mps: 2.0, drift_east_mps: 1.0}
  - {name: berg-b, north_m: 100.0, east_m: 150.0, drift_north_mps: 2.0, drift_east_mps: 2.0}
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
wind: {north_mps: 0.0, east_mps: 0.0}
planner: {targets: stationary, wind: none}
mpc:
  duration_s: 30.0
  replan_every_s: 1.0
  target_update_every_s: 1.0
  warm_start: true
  max_cpu_time_s: 0.5
output: out/thesis/mpc_targets_1s
