# base_small.yaml with a keep-out circle between the start and the target, a vessel and a
# recovery at it: the batch tests' sweep over zones (zones.sweep.yaml).
name: batch-test-zones
horizon: {segments: 10, segment_length_s: 1.0}
uav:
  start: {north_m: 0.0, east_m: 0.0, speed_mps: 11.2, heading_rad: 1.0}
targets:
  - {name: berg-a, north_m: 60.0, east_m: 60.0}
uncertainty: {alpha: 0.0, b: 5.0, k: 0.05, gamma: 100.0, initial: 100.0}
objective:
  kind: quadratic
  weights: {target: 10.0, accel: 120.0, bank: 5.0}
solver: {hessian: exact, tol: 1.0e-8, max_iter: 3000}
initial_guess: straight
vessel: {north_m: 0.0, east_m: -20.0, speed_mps: 1.0, course_rad: 0.0}
zones:
  - {name: floe, kind: keep_out, north_m: 30.0, east_m: 30.0, radius_m: 6.0, margin_m: 2.0}
recovery: {radius_m: 90.0, at_end: true}
