# Every position in degrees about the geo: origin, and more targets from GeoJSON.
name: geo-latlon
horizon: {segments: 20, segment_length_s: 1.0}
geo: {origin_lat_deg: 75.0, origin_lon_deg: -50.0, origin_alt_m: 0.0, altitude_m: 120.0}
uav:
  start: {lat_deg: 75.0001, lon_deg: -50.0002, speed_mps: 11.2, heading_rad: 1.0}
targets:
  - {name: berg-a, lat_deg: 75.001, lon_deg: -49.996}
  - grid: {origin_lat_deg: 74.999, origin_lon_deg: -50.001, rows: 1, cols: 2, spacing_m: 50}
targets_from: geojson/bergs.geojson
uncertainty: {alpha: 0.0, b: 5.0, k: 0.05, gamma: 100.0, initial: 100.0}
objective:
  kind: uncertainty
  weights: {target: 10.0, accel: 1.0, bank: 0.1}
vessel: {lat_deg: 74.998, lon_deg: -50.002, speed_mps: 2.0, course_rad: 0.5}
zones:
  - {name: ship, kind: keep_out, lat_deg: 75.003, lon_deg: -50.004, radius_m: 40.0}
  - {name: radio, kind: keep_in, centre: vessel, radius_m: 5000.0}
recovery: {radius_m: 50.0}
