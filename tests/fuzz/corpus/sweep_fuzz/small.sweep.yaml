# 2 objectives x 2 segment counts: the batch tests' sweep.
base: base_small.yaml
axes:
  objective.kind: [quadratic, uncertainty]
  horizon.segments: [10, 15]
overflight_radius_m: 5.0
