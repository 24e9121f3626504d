# Each objective (thesis typical weights) on the thesis's target sets T1, T2 and T4
# (docs/formulation.md "Reference scenarios"), 30 segments of 1 s, uncertainty model k = 0.03 as in
# row B10. 12 runs; compare.py draws one path panel per target set, one colour per objective.
# Run:  iceplan batch scenarios/sweeps/objectives_target_sets.sweep.yaml
base: base_small.yaml
output: out/sweeps/objectives_target_sets
set:
  horizon.segments: 30
  uncertainty.k: 0.03
axes:
  targets:
    t1: [{name: t00, north_m: 100.0, east_m: 100.0}]
    t2: [{name: t00, north_m: 100.0, east_m: 100.0}, {name: t01, north_m: 100.0, east_m: 150.0}]
    t4: [{name: t00, north_m: 100.0, east_m: 100.0}, {name: t01, north_m: 100.0, east_m: 150.0},
         {name: t10, north_m: 150.0, east_m: 100.0}, {name: t11, north_m: 150.0, east_m: 150.0}]
  objective.kind: [quadratic, norm, exponential, uncertainty]
overflight_radius_m: 5.0
sort: uncertainty_integral_total_s
