# Example: the quadratic-distance objective (thesis 3.5.1, eq. 3.11).
#
# Minimise W_T sum_j [(N_j - TN)^2 + (E_j - TE)^2] + W_a sum_j a_j^2 + W_r sum_j phi_j^2:
# the UAV is drawn towards the berg and then circles it as tightly as the bank limit allows.
# The pull grows with distance, so it works from any start, but it does not reward passing
# exactly overhead. Try: --set objective.weights.accel=10 (cheaper throttle, faster approach).
name: example-quadratic-track-one-berg
horizon:
  segments: 40            # S: the plan has S + 1 nodes
  segment_length_s: 1.0   # T: 40 s look-ahead
uav:
  start: {north_m: 0.0, east_m: 0.0, speed_mps: 14.0, heading_rad: 0.0}   # due north
  bounds:                 # thesis Table 3.1 (also the defaults when omitted)
    speed_mps: [11.2, 26.8]
    accel_mps2: [-3.0, 3.0]
    bank_deg: [-30.0, 30.0]
targets:
  - {name: berg-a, north_m: 250.0, east_m: 120.0}
objective:
  kind: quadratic
  weights: {target: 10.0, accel: 120.0, bank: 5.0}   # the thesis's typical weights (4.8.3)
solver:
  hessian: exact          # exact | bfgs
output: out/examples/quadratic_track_one_berg
