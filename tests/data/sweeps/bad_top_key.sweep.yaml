# Bad sweep file for batch_test: a misspelt top-level key
base: base_small.yaml
axis:
  horizon.segments: [10]
