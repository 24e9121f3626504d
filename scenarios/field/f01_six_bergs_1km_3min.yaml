# Field row F1: six bergs a radar reports over 1.2 km, surveyed in 3 minutes of 1 s segments.
# The uncertainty planner from a straight start ends at 3000 iterations with no berg observed;
# the route start (initial_guess: route, the default for two targets or more) flies the tour.
name: f01-six-bergs-1km-3min
horizon: {segments: 180, segment_length_s: 1.0}
uav:
  start: {north_m: 0.0, east_m: 0.0, speed_mps: 15.0, heading_rad: 0.8}
targets:
  - {name: b1, north_m: 250.0, east_m: 180.0}
  - {name: b2, north_m: 620.0, east_m: -150.0}
  - {name: b3, north_m: 900.0, east_m: 420.0}
  - {name: b4, north_m: 480.0, east_m: 760.0}
  - {name: b5, north_m: 1150.0, east_m: 980.0}
  - {name: b6, north_m: 150.0, east_m: 1100.0}
uncertainty: {alpha: 0.0, b: 5.0, k: 0.05, gamma: 100.0, initial: 100.0}
objective:
  kind: uncertainty
  weights: {target: 10.0, accel: 1.0, bank: 0.1}
output: out/field/f01_six_bergs_1km_3min
