# A short online field flight for tests/mpc/reroute_test.cpp: two bergs known at take-off and a
# third (berg-c, behind the UAV) that the radar reports at t = 6 s. The route start and
# mpc.reroute (the defaults) make the re-plan at t = 6 s a cold solve from a new route.
name: mpc-test-late-report
horizon: {segments: 20, segment_length_s: 1.0}
uav:
  start: {north_m: 0.0, east_m: 0.0, speed_mps: 15.0, heading_rad: 0.8}
targets:
  - {name: berg-a, north_m: 120.0, east_m: 110.0}
  - {name: berg-b, north_m: 160.0, east_m: 200.0}
  - {name: berg-c, north_m: -60.0, east_m: 40.0}
uncertainty: {alpha: 0.0, b: 5.0, k: 0.05, gamma: 100.0, initial: 100.0}
objective:
  kind: uncertainty
  weights: {target: 10.0, accel: 1.0, bank: 0.1}
planner: {targets: stationary, wind: none}
mpc:
  duration_s: 12.0
  replan_every_s: 2.0
  target_update_every_s: 1.0
  max_cpu_time_s: 20.0
  reports: [{target: berg-c, at_s: 6.0}]
output: out/tests/mpc_late_report
