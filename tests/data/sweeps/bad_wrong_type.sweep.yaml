# Bad sweep file for batch_test: a value of the wrong type
base: base_small.yaml
axes:
  horizon.segments: [10, ten]
