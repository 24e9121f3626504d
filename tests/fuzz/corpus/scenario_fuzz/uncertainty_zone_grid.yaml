# Example: the information-uncertainty objective (thesis 3.4.2 and 3.5.4) over a zone.
#
# Each target carries an uncertainty state U_t with dU/dt = U (alpha - b exp(-k rho)) + gamma:
# it grows by gamma while the UAV is away and collapses when it flies overhead. Minimising
# W_T sum_j sum_t U_{t,j} makes the UAV visit targets in turn ("memory"). A zone is surveyed
# as a grid of targets: the `grid:` entry expands to rows x cols targets named
# <prefix><row>_<col>, north-major. Per-target overrides of k, b, alpha, gamma, initial are
# allowed on plain targets and on grids.
name: example-uncertainty-zone-grid
horizon: {segments: 40, segment_length_s: 1.0}
uav:
  start: {north_m: 0.0, east_m: 0.0, speed_mps: 11.2, heading_rad: 1.0}
targets:
  - grid: {origin_north_m: 100.0, origin_east_m: 100.0, rows: 2, cols: 2, spacing_m: 50.0,
           name_prefix: zone}
uncertainty:            # defaults for every target (the values shown are the defaults)
  alpha: 0.0
  b: 5.0
  k: 0.02
  gamma: 100.0
  initial: 100.0
objective:
  kind: uncertainty
  weights: {target: 10.0, accel: 1.0, bank: 0.1}    # thesis 4.9 (four targets)
solver:
  hessian: exact
  ipopt: {print_level: 5}   # any Ipopt option, passed verbatim
initial_guess: straight     # straight (RK4, thesis 3.9) | collocation (zero-defect start)
output: out/examples/uncertainty_zone_grid
