# A small two-UAV plan for the figure tests (tests/figures/test_figures_team.sh on its output):
# not a thesis run. Two UAVs launched side by side share three targets within about 300 m;
# separation_m keeps them 20 m apart at every node. Solve it with
#   iceplan solve tests/figures/team_small.yaml --out DIR
# (DIR/team_summary.json and one file set per UAV in DIR/alpha/ and DIR/bravo/).
name: team-small-figures
horizon: {segments: 40, segment_length_s: 1.0}
uavs:
  - name: alpha
    start: {north_m: 0.0, east_m: -15.0, speed_mps: 15.0, heading_rad: 0.3}
  - name: bravo
    start: {north_m: 0.0, east_m: 15.0, speed_mps: 15.0, heading_rad: 1.2}
separation_m: 20.0
targets:
  - {name: berg-a, north_m: 250.0, east_m: 40.0}
  - {name: berg-b, north_m: 120.0, east_m: 230.0}
  - {name: berg-c, north_m: 280.0, east_m: 260.0}
uncertainty: {alpha: 0.0, b: 5.0, k: 0.05, gamma: 100.0, initial: 100.0}
objective:
  kind: uncertainty
  weights: {target: 10.0, accel: 1.0, bank: 0.1}
