name: team-geo  # tests/cli/team_cli_test.cpp: two UAVs from one launch point, per-UAV export altitudes
horizon: {segments: 40, segment_length_s: 1.0}
geo: {origin_lat_deg: 69.0, origin_lon_deg: 18.0, altitude_m: 100.0, uav_altitudes_m: {alpha: 90.0, bravo: 130.0}}
uavs:
  - {name: alpha, start: {north_m: 0.0, east_m: 0.0, speed_mps: 14.0, heading_rad: 0.0}}
  - {name: bravo, start: {north_m: 0.0, east_m: 0.0, speed_mps: 14.0, heading_rad: 0.0}}
separation_m: 25.0
targets:
  - {name: east, north_m: 120.0, east_m: 200.0}
  - {name: west, north_m: 120.0, east_m: -200.0}
  - {name: ahead, north_m: 350.0, east_m: 0.0}
uncertainty: {alpha: 0.0, b: 5.0, k: 0.05, gamma: 100.0, initial: 100.0}
objective: {kind: uncertainty, weights: {target: 10.0, accel: 1.0, bank: 0.1}}
zones:
  - {name: radio, kind: keep_in, north_m: 0.0, east_m: 0.0, radius_m: 1500.0}
output: out/team-geo
