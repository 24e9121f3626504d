name: latlon-without-geo
horizon: {segments: 20, segment_length_s: 1.0}
uav:
  start: {north_m: 0.0, east_m: 0.0, speed_mps: 11.2, heading_rad: 1.0}
targets:
  - {name: berg-a, lat_deg: 75.001, lon_deg: -49.996}
objective:
  kind: uncertainty
  weights: {target: 10.0, accel: 1.0, bank: 0.1}
