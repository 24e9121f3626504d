# Field row F10: F03 (ten bergs over 2 km, 5 minutes, a trawler's keep-out circle) recovered onto the
# vessel along an approach heading (recovery.heading_rad 3.0, within 0.2 rad): the last leg lines up.
# Written for scripts/bench_field.py (docs/benchmarks/); the route start is the default.
name: f10-ten-bergs-approach-heading
horizon: {segments: 150, segment_length_s: 2.0}
uav:
  start: {north_m: 0.0, east_m: 0.0, speed_mps: 15.0, heading_rad: 0.8}
targets:
  - {name: berg-01, north_m: 628.3, east_m: 997.3}
  - {name: berg-02, north_m: 865.9, east_m: 1128.6}
  - {name: berg-03, north_m: 1326.3, east_m: -55.8}
  - {name: berg-04, north_m: 223.7, east_m: 1642.4}
  - {name: berg-05, north_m: 666.8, east_m: 315.5}
  - {name: berg-06, north_m: 1992.2, east_m: 834.6}
  - {name: berg-07, north_m: 1705.6, east_m: 848.0}
  - {name: berg-08, north_m: 1350.3, east_m: 131.4}
  - {name: berg-09, north_m: 1342.7, east_m: 1709.7}
  - {name: berg-10, north_m: 1141.7, east_m: 1430.8}
uncertainty: {alpha: 0.0, b: 5.0, k: 0.05, gamma: 100.0, initial: 100.0}
objective:
  kind: uncertainty
  weights: {target: 10.0, accel: 1.0, bank: 0.1}
vessel: {north_m: 0.0, east_m: 0.0, speed_mps: 2.5, course_rad: 0.6}
recovery: {radius_m: 60.0, heading_rad: 3.0, heading_tolerance_rad: 0.2}
zones:
  - {name: trawler, kind: keep_out, north_m: 900.0, east_m: 700.0, radius_m: 60.0, margin_m: 10.0}
output: out/field/f10_ten_bergs_approach_heading
