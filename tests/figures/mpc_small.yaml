# A small online-planning flight for the figure tests (tests/figures/test_figures_mpc.sh): not a
# thesis run. Two targets (berg-b drifting), wind from the north unknown to the planner, a
# 10-segment horizon of 1.0 s re-planned every 2 s over a 6 s flight; the solve of step 1 fails
# on purpose (inject_failures_at_steps), so the plots have a fallback to mark. Fly it with
#   iceplan mpc tests/figures/mpc_small.yaml --compare-cold --out DIR
name: mpc-small-figures
horizon:
  segments: 10
  segment_length_s: 1.0
uav:
  start: {north_m: 0.0, east_m: 0.0, speed_mps: 11.2, heading_rad: 1.0}
  bounds:
    speed_mps: [11.2, 26.8]
    accel_mps2: [-3.0, 3.0]
    bank_deg: [-30.0, 30.0]
targets:
  - {name: berg-a, north_m: 60.0, east_m: 60.0}
  - {name: berg-b, north_m: 60.0, east_m: 100.0, drift_north_mps: 2.0, drift_east_mps: 1.0}
uncertainty: {alpha: 0.0, b: 5.0, k: 0.05, gamma: 100.0, initial: 100.0}
objective:
  kind: uncertainty
  weights: {target: 100.0, accel: 10.0, bank: 1.0}
solver:
  hessian: exact
  tol: 1.0e-8
  max_iter: 3000
initial_guess: straight
wind: {north_mps: -3.0, east_mps: 0.0}
planner: {targets: stationary, wind: none}
mpc:
  duration_s: 6.0
  replan_every_s: 2.0
  target_update_every_s: 2.0
  warm_start: true
  max_cpu_time_s: 5.0
  inject_failures_at_steps: [1]
