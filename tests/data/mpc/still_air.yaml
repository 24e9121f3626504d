# A short online flight for tests/mpc/mpc_test.cpp: the two stationary icebergs of Fig. 4.7
# (berg-a at (100, 100) m, berg-b at (100, 150) m), the uncertainty objective with Fig. 4.7's
# parameters, no wind, and a planner whose model is the world's (targets stationary, no wind):
# whatever the plant flies is exactly what the planner predicted, up to RK4 against
# Hermite-Simpson. A 12-segment horizon of 1 s re-planned every 2 s over 10 s (5 solves), so
# the tests stay fast; a generous CPU budget so a busy machine does not turn solves into
# overruns.
name: mpc-test-still-air
horizon: {segments: 12, segment_length_s: 1.0}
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
wind: {north_mps: 0.0, east_mps: 0.0}
planner: {targets: stationary, wind: none}
mpc:
  duration_s: 10.0
  replan_every_s: 2.0
  target_update_every_s: 2.0
  warm_start: true
  max_cpu_time_s: 5.0
output: out/tests/mpc_still_air
