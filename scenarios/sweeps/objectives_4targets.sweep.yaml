# The thesis's central comparison (chapter 4.8-4.9): which objective surveys icebergs best?
# The 2x2 grid T4 of row B6 under each of the four objectives, each with the thesis's typical
# weights for it (objective.weights_by_kind: quadratic 10/120/5, norm 10/100/1, exponential
# 100/1/1 with exponential_k 0.007, uncertainty 10/1/0.1 with the scenario's k = 0.05), at the
# thesis's two horizons. Every run is scored on one yardstick: closest approach and overflights
# per target, and the information uncertainty the scenario's uncertainty model gives along the
# planned path (so a quadratic-distance plan and an uncertainty plan compare on one measure).
# 8 runs. Run:  iceplan batch scenarios/sweeps/objectives_4targets.sweep.yaml
# Figures:      /usr/bin/python3 scripts/compare.py out/sweeps/objectives_4targets/summary.csv
base: ../thesis/b06_quadratic_4targets_exact.yaml
output: out/sweeps/objectives_4targets
axes:
  objective.kind: [quadratic, norm, exponential, uncertainty]
  horizon.segments: [30, 60]
overflight_radius_m: 5.0
sort: uncertainty_integral_total_s
