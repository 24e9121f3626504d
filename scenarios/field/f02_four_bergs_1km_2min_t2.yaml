# Field row F02: Four bergs over 1.2 km in 2 minutes of 2 s segments (the issue's second case).
# Written for scripts/bench_field.py (docs/benchmarks/); the route start is the default.
name: f02-four-bergs-1km-2min-t2
horizon: {segments: 60, segment_length_s: 2.0}
uav:
  start: {north_m: 0.0, east_m: 0.0, speed_mps: 15.0, heading_rad: 0.8}
targets:
  - {name: berg-01, north_m: 1152.5, east_m: 1131.1}
  - {name: berg-02, north_m: 181.1, east_m: -8.0}
  - {name: berg-03, north_m: 1022.3, east_m: 851.5}
  - {name: berg-04, north_m: 843.3, east_m: 286.7}
uncertainty: {alpha: 0.0, b: 5.0, k: 0.05, gamma: 100.0, initial: 100.0}
objective:
  kind: uncertainty
  weights: {target: 10.0, accel: 1.0, bank: 0.1}
output: out/field/f02_four_bergs_1km_2min_t2
