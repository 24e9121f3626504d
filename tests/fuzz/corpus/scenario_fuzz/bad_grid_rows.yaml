name: bad-grid-rows
horizon: {segments: 30, segment_length_s: 1.0}
uav:
  start: {north_m: 0.0, east_m: 0.0, speed_mps: 11.2, heading_rad: 1.0}
targets:
  - grid:
      origin_north_m: 100
      origin_east_m: 100
      rows: 0
      cols: 2
      spacing_m: 50
objective:
  kind: uncertainty
  weights: {target: 100.0, accel: 10.0, bank: 1.0}
