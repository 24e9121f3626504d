# Example: two UAVs re-planned together online (iceplan mpc with uavs:).
#
# Both take off from the vessel at the origin, 40 m apart, and survey four drifting bergs in a
# 5 m/s wind. Every 2 s the planner re-solves a 40 s plan of both UAVs from their measured
# states on the shared uncertainty, keeping them separation_m apart. At step 6 the uplink to
# bravo fails (mpc.inject_uav_failures_at_steps): bravo flies the rest of its previous plan,
# and alpha flies the new one only if the two keep the separation (mpc_log.csv and
# team_summary.json say what each flew).
#
# Run:    iceplan mpc scenarios/examples/online_two_uavs.yaml
# Draw:   /usr/bin/python3 scripts/figures.py out/examples/online_two_uavs --out figures
#         (the team's flight; out/examples/online_two_uavs/alpha for one UAV's figures)
# Export: iceplan export out/examples/online_two_uavs --format qgc   (mission_<name>.plan each)
name: example-online-two-uavs
horizon: {segments: 20, segment_length_s: 2.0}
uavs:
  - name: alpha
    start: {north_m: 0.0, east_m: -20.0, speed_mps: 14.0, heading_rad: 0.3}
  - name: bravo
    start: {north_m: 0.0, east_m: 20.0, speed_mps: 14.0, heading_rad: 1.2}
separation_m: 30.0
targets:
  - {name: berg-a, north_m: 250.0, east_m: 60.0, drift_north_mps: 0.5, drift_east_mps: 0.3}
  - {name: berg-b, north_m: 400.0, east_m: -80.0, drift_north_mps: 0.5, drift_east_mps: 0.3}
  - {name: berg-c, north_m: 120.0, east_m: 330.0, drift_north_mps: 0.5, drift_east_mps: 0.3}
  - {name: berg-d, north_m: 330.0, east_m: 420.0, drift_north_mps: 0.5, drift_east_mps: 0.3}
uncertainty: {alpha: 0.0, b: 5.0, k: 0.05, gamma: 100.0, initial: 100.0}
objective:
  kind: uncertainty
  weights: {target: 10.0, accel: 1.0, bank: 0.1}
wind: {north_mps: -5.0, east_mps: 0.0}
planner: {targets: constant_velocity, wind: known}
mpc:
  duration_s: 60.0
  replan_every_s: 2.0
  target_update_every_s: 2.0
  max_cpu_time_s: 1.0
  inject_uav_failures_at_steps: {bravo: [6]}
geo: {origin_lat_deg: 74.5, origin_lon_deg: -57.0, origin_alt_m: 0.0, altitude_m: 120.0,
      uav_altitudes_m: {bravo: 150.0}}
output: out/examples/online_two_uavs
