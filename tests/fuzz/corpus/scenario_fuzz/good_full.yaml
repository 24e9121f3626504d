# Uses every key of the scenario format; scenario_test.cpp checks each value.
name: full-example_1.0
horizon: {segments: 40, segment_length_s: 0.5}
uav:
  start: {north_m: 10.0, east_m: -20.0, speed_mps: 15.0, heading_rad: -2.5}
  bounds:
    speed_mps: [12.0, 25.0]
    accel_mps2: [-2.0, 4.0]
    bank_deg: [-45.0, 30.0]
targets:
  - {name: berg-a, north_m: 100.0, east_m: 150.0}
  - name: berg-b
    north_m: -50
    east_m: 75.5
    drift_north_mps: 2.0
    drift_east_mps: -1.0
    alpha: 0.1
    b: 3.0
    k: 0.2
    gamma: 50.0
    initial: 10.0
    exponential_k: 0.01
  - grid:
      origin_north_m: 200
      origin_east_m: 300
      rows: 2
      cols: 3
      spacing_m: 50
      name_prefix: g
      drift_north_mps: 0.5
      drift_east_mps: 0.25
      alpha: 0.01
      b: 4.0
      k: 0.03
      gamma: 80.0
      initial: 20.0
      exponential_k: 0.02
  - grid: {origin_north_m: -100, origin_east_m: 0, rows: 1, cols: 2, spacing_m: 10}
uncertainty: {alpha: 0.05, b: 6.0, k: 0.04, gamma: 90.0, initial: 120.0}
objective:
  kind: exponential
  weights: {target: 100.0, accel: 10.0, bank: 2}
  exponential_k: 0.008
solver:
  hessian: bfgs
  tol: 1.0e-6
  max_iter: 500
  ipopt:
    print_level: 0
    bound_push: 1e-8
    mu_strategy: adaptive
    warm_start_init_point: true
    derivative_test: 'none'
    max_cpu_time: 2
initial_guess: collocation
output: out/full
wind: {north_mps: -5.0, east_mps: 1.5}
planner: {targets: constant_velocity, wind: known}
geo: {origin_lat_deg: 75.0, origin_lon_deg: -40.0, origin_alt_m: 12.5, altitude_m: 150.0}
mpc:
  duration_s: 60.0
  replan_every_s: 1.5
  target_update_every_s: 0.5
  warm_start: false
  max_cpu_time_s: 0.75
  inject_failures_at_steps: [3, 4]
