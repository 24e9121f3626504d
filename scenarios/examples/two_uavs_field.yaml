# Example: two UAVs (`uavs:`) surveying one field of eight bergs over about 2 km.
#
# Both are launched from the vessel at the origin, on different headings. They share the
# targets' uncertainty: the observations of either UAV reduce it, so the uncertainty objective
# sends them to different bergs without an assignment of UAVs to targets. separation_m keeps
# them at least 30 m apart at every node; starting together, they are held to a distance that
# grows from 0 as they part. Each entry of `uavs:` is a `uav:` with a name (its mission file is
# mission_<name>.plan); `bounds:` may be given per UAV (default: thesis Table 3.1).
name: example-two-uavs-field
horizon: {segments: 120, segment_length_s: 2.0}
uavs:
  - name: alpha
    start: {north_m: 0.0, east_m: 0.0, speed_mps: 15.0, heading_rad: 0.6}
  - name: bravo
    start: {north_m: 0.0, east_m: 0.0, speed_mps: 15.0, heading_rad: 1.0}
separation_m: 30.0
targets:
  - {name: berg-1, north_m: 420.0, east_m: 310.0}
  - {name: berg-2, north_m: 910.0, east_m: 180.0}
  - {name: berg-3, north_m: 1480.0, east_m: 520.0}
  - {name: berg-4, north_m: 1850.0, east_m: 1130.0}
  - {name: berg-5, north_m: 1270.0, east_m: 1460.0}
  - {name: berg-6, north_m: 640.0, east_m: 1720.0}
  - {name: berg-7, north_m: 250.0, east_m: 1050.0}
  - {name: berg-8, north_m: 1020.0, east_m: 890.0}
uncertainty: {alpha: 0.0, b: 5.0, k: 0.05, gamma: 100.0, initial: 100.0}
objective:
  kind: uncertainty     # the only kind for several UAVs: observations add over the UAVs
  weights: {target: 10.0, accel: 1.0, bank: 0.1}
output: out/examples/two_uavs_field
