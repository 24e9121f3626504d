name: latlon
horizon: {segments: 10, segment_length_s: 1.0}
geo: {origin_lat_deg: 75.0, origin_lon_deg: -50.0}
uav:
  start: {lat_deg: 75.0001, lon_deg: -50.0002, speed_mps: 11.2, heading_rad: 1.0}
targets:
  - {name: berg-a, lat_deg: 75.001, lon_deg: -49.996}
  - grid: {origin_lat_deg: 74.999, origin_lon_deg: -50.001, rows: 1, cols: 2, spacing_m: 50}
objective:
  kind: uncertainty
  weights: {target: 10.0, accel: 1.0, bank: 0.1}
vessel: {lat_deg: 74.998, lon_deg: -50.002}
zones:
  - {name: ship, kind: keep_out, lat_deg: 75.003, lon_deg: -50.004, radius_m: 40.0}
#--set
targets[0].lat_deg=75.002
uav.start.lon_deg=-50.0001
