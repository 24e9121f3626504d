# Field row F09: Twelve drifting bergs over 2.5 km in wind, 10 minutes, a keep-out trawler, inside radio range, recovery.
# Written for scripts/bench_field.py (docs/benchmarks/); the route start is the default.
name: f09-twelve-bergs-radio-range
horizon: {segments: 300, segment_length_s: 2.0}
uav:
  start: {north_m: 0.0, east_m: 0.0, speed_mps: 15.0, heading_rad: 0.8}
targets:
  - {name: berg-01, north_m: 1291.8, east_m: 776.6, drift_north_mps: 0.16, drift_east_mps: 0.12}
  - {name: berg-02, north_m: 561.7, east_m: 2133.0, drift_north_mps: -0.15, drift_east_mps: -0.29}
  - {name: berg-03, north_m: 264.5, east_m: 1132.7, drift_north_mps: -0.13, drift_east_mps: 0.07}
  - {name: berg-04, north_m: 2271.2, east_m: -27.8, drift_north_mps: -0.02, drift_east_mps: 0.18}
  - {name: berg-05, north_m: 1497.1, east_m: 1445.8, drift_north_mps: -0.07, drift_east_mps: 0.34}
  - {name: berg-06, north_m: 342.0, east_m: 792.3, drift_north_mps: 0.11, drift_east_mps: 0.35}
  - {name: berg-07, north_m: 1832.8, east_m: 993.1, drift_north_mps: 0.10, drift_east_mps: -0.09}
  - {name: berg-08, north_m: 1881.4, east_m: 182.2, drift_north_mps: -0.19, drift_east_mps: 0.18}
  - {name: berg-09, north_m: 785.5, east_m: 55.1, drift_north_mps: 0.24, drift_east_mps: 0.04}
  - {name: berg-10, north_m: 1389.1, east_m: 2290.5, drift_north_mps: 0.13, drift_east_mps: -0.08}
  - {name: berg-11, north_m: 1578.5, east_m: 1879.1, drift_north_mps: -0.13, drift_east_mps: -0.09}
  - {name: berg-12, north_m: 1113.2, east_m: 1801.8, drift_north_mps: -0.33, drift_east_mps: -0.18}
uncertainty: {alpha: 0.0, b: 5.0, k: 0.05, gamma: 100.0, initial: 100.0}
objective:
  kind: uncertainty
  weights: {target: 10.0, accel: 1.0, bank: 0.1}
wind: {north_mps: -2.0, east_mps: -5.0}
planner: {targets: constant_velocity, wind: known}
vessel: {north_m: 0.0, east_m: 0.0, speed_mps: 2.0, course_rad: 0.3}
recovery: {radius_m: 60.0}
zones:
  - {name: trawler, kind: keep_out, north_m: 1200.0, east_m: 1000.0, radius_m: 70.0, margin_m: 10.0}
  - {name: radio, kind: keep_in, north_m: 1200.0, east_m: 1200.0, radius_m: 2200.0, margin_m: 50.0}
output: out/field/f09_twelve_bergs_radio_range
