# Example: an iceberg survey flown from a moving vessel, 75 N in the Barents Sea.
#
# Two bergs reported ahead of the ship; the UAV launches from the deck, keeps clear of the ship's
# own superstructure and of a second vessel working nearby, stays inside radio range of the
# ship (a keep-in circle that moves with it), and is back over the ship at the end of the
# horizon to be recovered. The bergs come in latitude and longitude, as ice services report
# them, placed about the geo: origin.
#
#   run:     iceplan solve scenarios/examples/iceberg_survey_from_vessel.yaml
#   draw:    python3 scripts/figures.py out/examples/iceberg_survey_from_vessel --out figures/ --kinds path
#   export:  iceplan export out/examples/iceberg_survey_from_vessel --format qgc --end rtl
name: example-iceberg-survey-from-vessel
horizon: {segments: 60, segment_length_s: 1.0}
uav:
  start: {north_m: 0.0, east_m: 40.0, speed_mps: 14.0, heading_rad: 0.3}
targets:
  - {name: berg-a, lat_deg: 75.0034, lon_deg: 30.0056}      # as the ice service reports them
  - {name: berg-b, lat_deg: 75.00233, lon_deg: 29.99792}
uncertainty: {alpha: 0.0, b: 5.0, k: 0.05, gamma: 100.0, initial: 100.0}
objective:
  kind: uncertainty
  weights: {target: 100.0, accel: 10.0, bank: 1.0}
vessel: {north_m: 0.0, east_m: 0.0, speed_mps: 2.5, course_rad: 0.2}
zones:
  - {name: own-ship, kind: keep_out, centre: vessel, radius_m: 25.0, margin_m: 3.0}
  - {name: trawler, kind: keep_out, north_m: 180.0, east_m: 40.0, radius_m: 40.0, margin_m: 5.0}
  - {name: radio, kind: keep_in, centre: vessel, radius_m: 1500.0, margin_m: 100.0}
recovery: {radius_m: 60.0}
geo: {origin_lat_deg: 75.0, origin_lon_deg: 30.0, origin_alt_m: 0.0, altitude_m: 120.0}
output: out/examples/iceberg_survey_from_vessel
