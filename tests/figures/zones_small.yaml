# A small plan with zones for the figure tests (tests/figures/test_figures.sh on its output) and
# the summary-key check: not a thesis run. One target behind a drifting keep-out circle (with a
# planning margin), a vessel steaming north-east with a keep-in circle centred on it, and a
# recovery at the vessel at the end of the 30 s horizon. Solve it with
#   iceplan solve tests/figures/zones_small.yaml --out DIR
name: zones-small-figures
horizon:
  segments: 30
  segment_length_s: 1.0
uav:
  start: {north_m: 0.0, east_m: 0.0, speed_mps: 11.2, heading_rad: 1.0}
  bounds:
    speed_mps: [11.2, 26.8]
    accel_mps2: [-3.0, 3.0]
    bank_deg: [-30.0, 30.0]
targets:
  - {name: berg-a, north_m: 100.0, east_m: 100.0}
uncertainty: {alpha: 0.0, b: 5.0, k: 0.05, gamma: 100.0, initial: 100.0}
objective:
  kind: uncertainty
  weights: {target: 100.0, accel: 10.0, bank: 1.0}
solver:
  hessian: exact
  tol: 1.0e-8
  max_iter: 3000
initial_guess: straight
vessel: {north_m: -20.0, east_m: 30.0, speed_mps: 2.0, course_rad: 0.5}
zones:
  - {name: floe, kind: keep_out, north_m: 50.0, east_m: 45.0, radius_m: 15.0, margin_m: 5.0,
     drift_east_mps: 0.5}
  - {name: radio, kind: keep_in, centre: vessel, radius_m: 300.0, margin_m: 20.0}
recovery: {radius_m: 40.0, at_end: true}
