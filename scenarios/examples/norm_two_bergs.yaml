# Example: the distance-norm objective (thesis 3.5.2, eq. 3.12).
#
# Minimise W_T sum_j sum_t rho_{t,j} (+ input effort): a linear pull towards every berg, steep
# all the way in, so paths pass closer to the targets than the quadratic objective's. Here two
# bergs 80 m apart: the optimum shuttles between them.
name: example-norm-two-bergs
horizon: {segments: 45, segment_length_s: 1.0}
uav:
  start: {north_m: 0.0, east_m: 0.0, speed_mps: 11.2, heading_rad: 0.8}
targets:
  - {name: berg-a, north_m: 150.0, east_m: 100.0}
  - {name: berg-b, north_m: 150.0, east_m: 180.0}
objective:
  kind: norm
  weights: {target: 10.0, accel: 100.0, bank: 1.0}   # thesis 4.8.3
output: out/examples/norm_two_bergs
