# Field row F05: Fifteen bergs over 3 km, 8 minutes, drift and wind, recovery at the vessel.
# Written for scripts/bench_field.py (docs/benchmarks/); the route start is the default.
name: f05-fifteen-bergs-3km-8min
horizon: {segments: 240, segment_length_s: 2.0}
uav:
  start: {north_m: 0.0, east_m: 0.0, speed_mps: 15.0, heading_rad: 0.8}
targets:
  - {name: berg-01, north_m: 1981.8, east_m: 2147.9, drift_north_mps: 0.08, drift_east_mps: 0.28}
  - {name: berg-02, north_m: 2447.0, east_m: 2810.1, drift_north_mps: -0.11, drift_east_mps: -0.27}
  - {name: berg-03, north_m: 378.3, east_m: 1236.6, drift_north_mps: 0.12, drift_east_mps: -0.09}
  - {name: berg-04, north_m: 2847.1, east_m: 1841.6, drift_north_mps: -0.08, drift_east_mps: 0.10}
  - {name: berg-05, north_m: 2732.4, east_m: 73.6, drift_north_mps: 0.06, drift_east_mps: 0.08}
  - {name: berg-06, north_m: 1566.5, east_m: 513.7, drift_north_mps: -0.07, drift_east_mps: 0.21}
  - {name: berg-07, north_m: 1768.2, east_m: 1594.0, drift_north_mps: 0.23, drift_east_mps: 0.00}
  - {name: berg-08, north_m: 335.4, east_m: 415.2, drift_north_mps: -0.08, drift_east_mps: 0.13}
  - {name: berg-09, north_m: 1054.6, east_m: 2723.9, drift_north_mps: 0.08, drift_east_mps: -0.17}
  - {name: berg-10, north_m: 2367.5, east_m: 226.7, drift_north_mps: -0.08, drift_east_mps: 0.17}
  - {name: berg-11, north_m: 1967.1, east_m: 118.1, drift_north_mps: -0.03, drift_east_mps: -0.10}
  - {name: berg-12, north_m: 304.8, east_m: 2575.6, drift_north_mps: 0.09, drift_east_mps: -0.01}
  - {name: berg-13, north_m: 865.5, east_m: 411.1, drift_north_mps: -0.00, drift_east_mps: -0.27}
  - {name: berg-14, north_m: 2952.5, east_m: 2578.9, drift_north_mps: 0.25, drift_east_mps: 0.03}
  - {name: berg-15, north_m: 1755.9, east_m: 1936.8, drift_north_mps: -0.14, drift_east_mps: 0.16}
uncertainty: {alpha: 0.0, b: 5.0, k: 0.05, gamma: 100.0, initial: 100.0}
objective:
  kind: uncertainty
  weights: {target: 10.0, accel: 1.0, bank: 0.1}
wind: {north_mps: 3.0, east_mps: -4.0}
planner: {targets: constant_velocity, wind: known}
vessel: {north_m: 0.0, east_m: 0.0, speed_mps: 3.0, course_rad: 1.2}
recovery: {radius_m: 60.0}
output: out/field/f05_fifteen_bergs_3km_8min
