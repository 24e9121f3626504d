# A small base scenario for the batch tests: one target, 10 segments of 1 s, so that every
# objective solves in well under a second.
name: batch-test-base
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
