# Example: the exponential ("negative bell") objective (thesis 3.5.3, eq. 3.16).
#
# Minimise -W_T sum_j sum_t exp(-k_t rho_{t,j}) (+ input effort): strongly rewards being right
# over a berg and is nearly flat far away, so the start must already "see" the targets
# (k small enough that exp(-k rho) is not ~0 at the start). Per-target k overrides the
# scenario-wide `objective.exponential_k`.
name: example-exponential-overfly
horizon: {segments: 60, segment_length_s: 1.0}
uav:
  start: {north_m: 0.0, east_m: 0.0, speed_mps: 11.2, heading_rad: 1.0}
targets:
  - {name: berg-a, north_m: 100.0, east_m: 100.0}
  - {name: berg-b, north_m: 150.0, east_m: 150.0, exponential_k: 0.01}
objective:
  kind: exponential
  weights: {target: 100.0, accel: 1.0, bank: 1.0}    # thesis 4.8.3
  exponential_k: 0.007
output: out/examples/exponential_overfly
