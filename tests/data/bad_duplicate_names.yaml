name: bad-duplicate-names
horizon: {segments: 30, segment_length_s: 1.0}
uav:
  start: {north_m: 0.0, east_m: 0.0, speed_mps: 11.2, heading_rad: 1.0}
targets:
  - {name: g0_1, north_m: 100.0, east_m: 100.0}
  - grid: {origin_north_m: 0, origin_east_m: 0, rows: 2, cols: 2, spacing_m: 50, name_prefix: g}
objective:
  kind: uncertainty
  weights: {target: 100.0, accel: 10.0, bank: 1.0}
