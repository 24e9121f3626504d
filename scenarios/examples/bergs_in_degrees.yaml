# Example: iceberg reports in degrees (docs/usage.md, "Positions in latitude and longitude").
#
# Positions are latitude/longitude about the geo: origin, placed on the tangent plane there; two
# of the three bergs come from a GeoJSON FeatureCollection, as QGIS or an ice service exports
# them. summary.json gives every position in both forms, and `iceplan export` maps the plan
# back to the same degrees.
name: example-bergs-in-degrees
horizon: {segments: 40, segment_length_s: 1.0}
geo: {origin_lat_deg: 75.0, origin_lon_deg: -50.0, origin_alt_m: 0.0, altitude_m: 120.0}
uav:
  start: {lat_deg: 75.0, lon_deg: -50.0, speed_mps: 11.2, heading_rad: 0.8}
targets:
  - {name: berg-a, lat_deg: 75.0012, lon_deg: -49.9965}
targets_from: bergs.geojson        # berg-b, berg-c: relative to this file's directory
uncertainty: {alpha: 0.0, b: 5.0, k: 0.05, gamma: 100.0, initial: 100.0}
objective:
  kind: uncertainty
  weights: {target: 10.0, accel: 1.0, bank: 0.1}   # thesis 4.9
output: out/examples/bergs_in_degrees
