# scenarios/thesis/mpc_wind.yaml made small for tests/mpc/mpc_test.cpp: the same world (two
# stationary targets, a constant 5 m/s wind from the north that the planner does not know) and
# the same re-planning every 2 s, but a 15-segment horizon over a 16 s flight (8 solves)
# instead of 30 segments over 30 s, so the test runs in seconds. Still a real wind flight: the
# plant drifts 5 m south every second of it and every re-plan starts from the drifted state.
# The thesis's CPU budget of 1 s per solve.
name: mpc-test-wind
horizon: {segments: 15, segment_length_s: 1.0}
uav:
  start: {north_m: 0.0, east_m: 0.0, speed_mps: 11.2, heading_rad: 1.0}
  bounds:
    speed_mps: [11.2, 26.8]
    accel_mps2: [-3.0, 3.0]
    bank_deg: [-30.0, 30.0]
targets:
  - {name: berg-a, north_m: 100.0, east_m: 100.0}
  - {name: berg-b, north_m: 100.0, east_m: 150.0}
uncertainty: {alpha: 0.0, b: 5.0, k: 0.05, gamma: 100.0, initial: 100.0}
objective:
  kind: uncertainty
  weights: {target: 100.0, accel: 10.0, bank: 1.0}
solver: {hessian: exact, tol: 1.0e-8, max_iter: 3000, ipopt: {}}
initial_guess: straight
wind: {north_mps: -5.0, east_mps: 0.0}   # 5 m/s from the north
planner: {targets: stationary, wind: none}
mpc:
  duration_s: 16.0
  replan_every_s: 2.0
  target_update_every_s: 2.0
  warm_start: true
  max_cpu_time_s: 1.0
output: out/tests/mpc_wind
