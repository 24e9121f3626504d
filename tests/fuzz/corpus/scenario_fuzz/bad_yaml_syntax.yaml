name: bad-yaml-syntax
horizon: {segments: 30, segment_length_s: 1.0
uav:
  start: {north_m: 0.0, east_m: 0.0, speed_mps: 11.2, heading_rad: 1.0}
