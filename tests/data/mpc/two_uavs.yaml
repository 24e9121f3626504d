# A short online flight of a team for tests/mpc/team_mpc_test.cpp: two UAVs launched 40 m apart
# towards four drifting bergs in a 4 m/s wind, kept 30 m apart, re-planned together every 2 s
# over a 16 s horizon for 14 s (7 solves). The planner knows the drift and the wind, so the
# plant flies close to what it predicted. A generous CPU budget so a busy machine does not turn
# solves into overruns.
name: mpc-test-two-uavs
horizon: {segments: 16, segment_length_s: 1.0}
uavs:
  - name: alpha
    start: {north_m: 0.0, east_m: -20.0, speed_mps: 14.0, heading_rad: 0.3}
  - name: bravo
    start: {north_m: 0.0, east_m: 20.0, speed_mps: 14.0, heading_rad: 1.2}
separation_m: 30.0
targets:
  - {name: berg-a, north_m: 150.0, east_m: 20.0, drift_north_mps: 0.5, drift_east_mps: 0.3}
  - {name: berg-b, north_m: 220.0, east_m: -60.0, drift_north_mps: 0.5, drift_east_mps: 0.3}
  - {name: berg-c, north_m: 80.0, east_m: 180.0, drift_north_mps: 0.5, drift_east_mps: 0.3}
  - {name: berg-d, north_m: 190.0, east_m: 230.0, drift_north_mps: 0.5, drift_east_mps: 0.3}
uncertainty: {alpha: 0.0, b: 5.0, k: 0.05, gamma: 100.0, initial: 100.0}
objective:
  kind: uncertainty
  weights: {target: 10.0, accel: 1.0, bank: 0.1}
wind: {north_mps: -4.0, east_mps: 0.0}
planner: {targets: constant_velocity, wind: known}
mpc:
  duration_s: 14.0
  replan_every_s: 2.0
  target_update_every_s: 2.0
  max_cpu_time_s: 20.0
geo: {origin_lat_deg: 74.5, origin_lon_deg: -57.0, origin_alt_m: 0.0, altitude_m: 120.0,
      uav_altitudes_m: {bravo: 150.0}}
output: out/tests/mpc_two_uavs
