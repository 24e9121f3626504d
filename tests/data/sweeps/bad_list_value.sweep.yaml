# Bad sweep file for batch_test: a list value in a list axis (it needs a name)
base: base_small.yaml
axes:
  targets: [[{name: a, north_m: 100, east_m: 100}]]
