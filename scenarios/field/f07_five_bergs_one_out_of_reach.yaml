# Field row F07: Five bergs within 1 km and a sixth 9 km away that no tour reaches in 3 minutes: named, not an error.
# Written for scripts/bench_field.py (docs/benchmarks/); the route start is the default.
name: f07-five-bergs-one-out-of-reach
horizon: {segments: 180, segment_length_s: 1.0}
uav:
  start: {north_m: 0.0, east_m: 0.0, speed_mps: 15.0, heading_rad: 0.8}
targets:
  - {name: berg-01, north_m: 391.4, east_m: 65.9}
  - {name: berg-02, north_m: 685.8, east_m: -20.3}
  - {name: berg-03, north_m: 582.3, east_m: 302.3}
  - {name: berg-04, north_m: 152.2, east_m: 458.2}
  - {name: berg-05, north_m: 162.9, east_m: -0.2}
  - {name: berg-06, north_m: 9000.0, east_m: 2000.0}
uncertainty: {alpha: 0.0, b: 5.0, k: 0.05, gamma: 100.0, initial: 100.0}
objective:
  kind: uncertainty
  weights: {target: 10.0, accel: 1.0, bank: 0.1}
output: out/field/f07_five_bergs_one_out_of_reach
