# Online field row: F04 online with a ninth berg (berg-09) that the radar reports only at t = 60 s
# (mpc.reports). With mpc.reroute (the default) the re-plan then is solved cold from a new route.
# Run: iceplan mpc scenarios/field/online/f04_online_late_report.yaml (docs/benchmarks/2026-12-23-online-reroute.md).
name: online-f04-late-report
horizon: {segments: 240, segment_length_s: 1.0}
uav:
  start: {north_m: 0.0, east_m: 0.0, speed_mps: 15.0, heading_rad: 0.8}
targets:
  - {name: berg-01, north_m: 468.7, east_m: 20.2, drift_north_mps: -0.06, drift_east_mps: -0.54}
  - {name: berg-02, north_m: 684.7, east_m: 105.7, drift_north_mps: 0.16, drift_east_mps: -0.15}
  - {name: berg-03, north_m: 239.8, east_m: 512.6, drift_north_mps: -0.36, drift_east_mps: -0.29}
  - {name: berg-04, north_m: 1389.2, east_m: 1170.7, drift_north_mps: -0.25, drift_east_mps: -0.01}
  - {name: berg-05, north_m: 1183.0, east_m: 216.2, drift_north_mps: -0.21, drift_east_mps: 0.04}
  - {name: berg-06, north_m: 874.5, east_m: 306.5, drift_north_mps: 0.50, drift_east_mps: -0.22}
  - {name: berg-07, north_m: 439.4, east_m: 1380.3, drift_north_mps: -0.29, drift_east_mps: -0.09}
  - {name: berg-08, north_m: 568.3, east_m: 884.5, drift_north_mps: 0.35, drift_east_mps: -0.23}
  - {name: berg-09, north_m: 1050.0, east_m: 700.0, drift_north_mps: -0.10, drift_east_mps: 0.20}
uncertainty: {alpha: 0.0, b: 5.0, k: 0.05, gamma: 100.0, initial: 100.0}
objective:
  kind: uncertainty
  weights: {target: 10.0, accel: 1.0, bank: 0.1}
wind: {north_mps: -6.0, east_mps: 2.0}
planner: {targets: constant_velocity, wind: known}
output: out/field/online_f04_late_report
mpc: {duration_s: 240.0, replan_every_s: 10.0, target_update_every_s: 1.0, warm_start: true, max_cpu_time_s: 10.0,
      reports: [{target: berg-09, at_s: 60.0}]}
