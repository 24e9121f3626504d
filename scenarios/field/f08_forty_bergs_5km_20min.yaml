# Field row F08: Forty bergs over 5 km, 20 minutes, drift, wind, a rig's keep-out zone, recovery at the vessel.
# Written for scripts/bench_field.py (docs/benchmarks/); the route start is the default.
name: f08-forty-bergs-5km-20min
horizon: {segments: 600, segment_length_s: 2.0}
uav:
  start: {north_m: 0.0, east_m: 0.0, speed_mps: 15.0, heading_rad: 0.8}
targets:
  - {name: berg-01, north_m: 1520.2, east_m: 4792.6, drift_north_mps: -0.09, drift_east_mps: -0.05}
  - {name: berg-02, north_m: 1068.5, east_m: 3376.5, drift_north_mps: 0.06, drift_east_mps: 0.04}
  - {name: berg-03, north_m: 883.3, east_m: 860.9, drift_north_mps: 0.10, drift_east_mps: 0.08}
  - {name: berg-04, north_m: 4996.1, east_m: 651.7, drift_north_mps: -0.11, drift_east_mps: 0.13}
  - {name: berg-05, north_m: 3388.4, east_m: 2025.2, drift_north_mps: -0.16, drift_east_mps: -0.00}
  - {name: berg-06, north_m: 2539.1, east_m: 2222.4, drift_north_mps: 0.07, drift_east_mps: -0.01}
  - {name: berg-07, north_m: 1365.0, east_m: 4067.9, drift_north_mps: 0.08, drift_east_mps: 0.01}
  - {name: berg-08, north_m: 590.0, east_m: 967.2, drift_north_mps: -0.11, drift_east_mps: 0.09}
  - {name: berg-09, north_m: 2334.5, east_m: 4461.4, drift_north_mps: -0.00, drift_east_mps: -0.11}
  - {name: berg-10, north_m: 2205.8, east_m: 125.5, drift_north_mps: 0.06, drift_east_mps: -0.01}
  - {name: berg-11, north_m: 1662.6, east_m: 4953.8, drift_north_mps: 0.05, drift_east_mps: -0.08}
  - {name: berg-12, north_m: 783.9, east_m: 2910.9, drift_north_mps: 0.05, drift_east_mps: -0.05}
  - {name: berg-13, north_m: 2197.4, east_m: 3134.6, drift_north_mps: 0.16, drift_east_mps: -0.04}
  - {name: berg-14, north_m: 2023.0, east_m: 3302.2, drift_north_mps: 0.14, drift_east_mps: -0.01}
  - {name: berg-15, north_m: 2739.1, east_m: 3073.5, drift_north_mps: 0.09, drift_east_mps: 0.18}
  - {name: berg-16, north_m: 4556.2, east_m: 2698.5, drift_north_mps: -0.07, drift_east_mps: 0.03}
  - {name: berg-17, north_m: 1139.6, east_m: -145.9, drift_north_mps: -0.10, drift_east_mps: -0.08}
  - {name: berg-18, north_m: 4757.2, east_m: 2187.7, drift_north_mps: -0.08, drift_east_mps: 0.01}
  - {name: berg-19, north_m: 3105.3, east_m: 3509.2, drift_north_mps: 0.10, drift_east_mps: 0.10}
  - {name: berg-20, north_m: 4464.3, east_m: 1071.1, drift_north_mps: -0.07, drift_east_mps: 0.02}
  - {name: berg-21, north_m: 2105.1, east_m: 4329.4, drift_north_mps: -0.15, drift_east_mps: 0.06}
  - {name: berg-22, north_m: 1107.4, east_m: 3703.6, drift_north_mps: -0.03, drift_east_mps: -0.12}
  - {name: berg-23, north_m: 3659.7, east_m: 4725.0, drift_north_mps: -0.09, drift_east_mps: 0.07}
  - {name: berg-24, north_m: 4295.7, east_m: 2269.9, drift_north_mps: 0.01, drift_east_mps: 0.09}
  - {name: berg-25, north_m: 1389.4, east_m: 325.9, drift_north_mps: -0.07, drift_east_mps: 0.02}
  - {name: berg-26, north_m: 2879.2, east_m: 2303.8, drift_north_mps: -0.02, drift_east_mps: -0.16}
  - {name: berg-27, north_m: 821.4, east_m: 4467.7, drift_north_mps: -0.05, drift_east_mps: -0.04}
  - {name: berg-28, north_m: 2783.4, east_m: 3357.1, drift_north_mps: -0.08, drift_east_mps: 0.09}
  - {name: berg-29, north_m: 1489.8, east_m: 841.4, drift_north_mps: 0.16, drift_east_mps: 0.11}
  - {name: berg-30, north_m: 553.6, east_m: 1387.8, drift_north_mps: 0.00, drift_east_mps: -0.13}
  - {name: berg-31, north_m: 1700.8, east_m: 1828.7, drift_north_mps: -0.02, drift_east_mps: -0.08}
  - {name: berg-32, north_m: 2196.2, east_m: 4088.7, drift_north_mps: 0.02, drift_east_mps: 0.13}
  - {name: berg-33, north_m: 4511.6, east_m: 463.9, drift_north_mps: -0.01, drift_east_mps: -0.15}
  - {name: berg-34, north_m: 2283.2, east_m: 414.0, drift_north_mps: 0.15, drift_east_mps: 0.01}
  - {name: berg-35, north_m: 3484.3, east_m: 4861.7, drift_north_mps: 0.14, drift_east_mps: -0.09}
  - {name: berg-36, north_m: 1408.1, east_m: 3715.6, drift_north_mps: 0.18, drift_east_mps: -0.09}
  - {name: berg-37, north_m: 1850.2, east_m: -427.3, drift_north_mps: 0.02, drift_east_mps: 0.10}
  - {name: berg-38, north_m: 3939.3, east_m: 1380.0, drift_north_mps: -0.19, drift_east_mps: -0.06}
  - {name: berg-39, north_m: 1265.7, east_m: 1895.8, drift_north_mps: -0.13, drift_east_mps: 0.14}
  - {name: berg-40, north_m: 2507.2, east_m: 1798.8, drift_north_mps: 0.08, drift_east_mps: -0.11}
uncertainty: {alpha: 0.0, b: 5.0, k: 0.05, gamma: 100.0, initial: 100.0}
objective:
  kind: uncertainty
  weights: {target: 10.0, accel: 1.0, bank: 0.1}
wind: {north_mps: 4.0, east_mps: 4.0}
planner: {targets: constant_velocity, wind: known}
vessel: {north_m: 0.0, east_m: 0.0, speed_mps: 3.0, course_rad: 0.8}
recovery: {radius_m: 60.0}
zones:
  # Off the vessel's track: at (2500, 2500) the vessel sailed into it, and recovery with it.
  - {name: rig, kind: keep_out, north_m: 3500.0, east_m: 3000.0, radius_m: 150.0, margin_m: 20.0}
output: out/field/f08_forty_bergs_5km_20min
