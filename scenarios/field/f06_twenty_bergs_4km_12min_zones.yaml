# Field row F06: Twenty bergs over 4 km, 12 minutes, two keep-out zones.
# Written for scripts/bench_field.py (docs/benchmarks/); the route start is the default.
name: f06-twenty-bergs-4km-12min-zones
horizon: {segments: 360, segment_length_s: 2.0}
uav:
  start: {north_m: 0.0, east_m: 0.0, speed_mps: 15.0, heading_rad: 0.8}
targets:
  - {name: berg-01, north_m: 3256.0, east_m: 3216.6}
  - {name: berg-02, north_m: 2146.1, east_m: 751.1}
  - {name: berg-03, north_m: 401.6, east_m: 2516.4}
  - {name: berg-04, north_m: 2092.9, east_m: 2942.8}
  - {name: berg-05, north_m: 1743.4, east_m: 2988.6}
  - {name: berg-06, north_m: 1381.7, east_m: 3128.4}
  - {name: berg-07, north_m: 3027.4, east_m: 1421.6}
  - {name: berg-08, north_m: 2337.9, east_m: 2601.0}
  - {name: berg-09, north_m: 1094.7, east_m: 2035.9}
  - {name: berg-10, north_m: 3298.4, east_m: 768.3}
  - {name: berg-11, north_m: 3292.1, east_m: 2617.0}
  - {name: berg-12, north_m: 3439.4, east_m: 1076.6}
  - {name: berg-13, north_m: 735.3, east_m: 3121.2}
  - {name: berg-14, north_m: 3297.2, east_m: 1558.9}
  - {name: berg-15, north_m: 737.6, east_m: 467.5}
  - {name: berg-16, north_m: 2685.7, east_m: 881.2}
  - {name: berg-17, north_m: 3824.9, east_m: 2189.7}
  - {name: berg-18, north_m: 1123.1, east_m: 2483.8}
  - {name: berg-19, north_m: 1697.4, east_m: 3704.0}
  - {name: berg-20, north_m: 3674.2, east_m: 1864.5}
uncertainty: {alpha: 0.0, b: 5.0, k: 0.05, gamma: 100.0, initial: 100.0}
objective:
  kind: uncertainty
  weights: {target: 10.0, accel: 1.0, bank: 0.1}
zones:
  - {name: rig, kind: keep_out, north_m: 2000.0, east_m: 1800.0, radius_m: 150.0, margin_m: 20.0}
  - {name: trawler, kind: keep_out, north_m: 900.0, east_m: 2800.0, radius_m: 80.0, margin_m: 10.0}
output: out/field/f06_twenty_bergs_4km_12min_zones
