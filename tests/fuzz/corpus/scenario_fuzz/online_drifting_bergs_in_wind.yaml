# Example: online planning (iceplan mpc) with a planner that knows the drift and the wind.
#
# Two icebergs drift north-east while a 5 m/s wind blows from the north. Every 2 s the planner
# re-solves a 30 s plan from the UAV's measured state with the bergs' latest reported positions
# (reports every 2 s), extrapolated by their drift to the time of the solve because
# `planner.targets` is constant_velocity; `planner.wind: known` puts the wind into the position
# rates of the model. Set both back to stationary / none for the thesis's planner (section
# 4.10) and compare: scripts/beyond_thesis.py does exactly that for the thesis's scenarios.
# Re-solves are hot-started from the previous plan; a re-solve that fails or overruns its
# 0.5 s CPU budget flies the rest of the last plan (mpc_log.csv says so). `geo:` places the
# local frame at 74.5 N, 57 W (Baffin Bay) so the flight exports as a mission.
#
# Run:    iceplan mpc scenarios/examples/online_drifting_bergs_in_wind.yaml
# Draw:   /usr/bin/python3 scripts/figures.py out/examples/online_drifting_bergs_in_wind --out figures
# Export: iceplan export out/examples/online_drifting_bergs_in_wind --format qgc --tolerance-m 3
name: example-online-drifting-bergs-in-wind
horizon: {segments: 30, segment_length_s: 1.0}
uav:
  start: {north_m: 0.0, east_m: 0.0, speed_mps: 11.2, heading_rad: 1.0}
targets:
  - {name: berg-a, north_m: 100.0, east_m: 100.0, drift_north_mps: 2.0, drift_east_mps: 1.0}
  - {name: berg-b, north_m: 100.0, east_m: 150.0, drift_north_mps: 2.0, drift_east_mps: 2.0}
uncertainty: {alpha: 0.0, b: 5.0, k: 0.05, gamma: 100.0, initial: 100.0}
objective:
  kind: uncertainty
  weights: {target: 100.0, accel: 10.0, bank: 1.0}
wind: {north_mps: -5.0, east_mps: 0.0}          # the truth the UAV flies in: 5 m/s from the north
planner: {targets: constant_velocity, wind: known}
mpc:
  duration_s: 30.0
  replan_every_s: 2.0                           # a multiple of segment_length_s
  target_update_every_s: 2.0
  warm_start: true
  max_cpu_time_s: 0.5                           # per re-solve; the first plan has no budget
geo: {origin_lat_deg: 74.5, origin_lon_deg: -57.0, origin_alt_m: 0.0, altitude_m: 120.0}
output: out/examples/online_drifting_bergs_in_wind
