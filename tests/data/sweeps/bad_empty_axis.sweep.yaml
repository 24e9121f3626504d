# Bad sweep file for batch_test: an axis without values
base: base_small.yaml
axes:
  objective.kind: [quadratic]
  horizon.segments: []
