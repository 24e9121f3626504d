# Thesis chapter 4 reproduction: mpc-wind (online planning against a wind disturbance).
# Used by:
#   - Fig. 4.11, section 4.10.7: the first plan, the first plan's inputs flown open loop in the
#     wind (open_loop.csv), and the path flown by the NMPC re-planning every 2 s (flown.csv)
# In words: the two targets of Fig. 4.7 (berg-a at (100, 100) m, berg-b at (100, 150) m, both
#   stationary), the uncertainty objective with Fig. 4.7's parameters (alpha = 0, b = 5,
#   k = 0.05, gamma = 100, U(0) = 100; W_T = 100, W_a = 10, W_r = 1), a 30-segment horizon of
#   1.0 s re-planned every 2 s over a 30 s flight. The world has a constant wind of 5 m/s from
#   the north (the air moves south); the planner does not know it (planner.wind: none), so
#   every plan assumes still air and the re-plans correct for the drift. Hot start on; 1 s CPU
#   budget per solve (the thesis's solves took 0.5-1.5 s, which is why it re-planned every 2 s).
# Thesis result: the open-loop flight ends 150 m south of the plan; the NMPC path follows the
#   first plan while berg-a is the closer target, then turns wide in the wind and ends far from
#   both targets.
# Run:  iceplan mpc scenarios/thesis/mpc_wind.yaml   (writes out/thesis/mpc_wind)
name: mpc-wind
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
output: out/thesis/mpc_wind
