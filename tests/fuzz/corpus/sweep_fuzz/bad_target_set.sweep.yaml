# Bad sweep file for batch_test: a named target set with a target missing east_m
base: base_small.yaml
axes:
  targets:
    t1: [{name: a, north_m: 100, east_m: 100}]
    t2: [{name: a, north_m: 100}, {name: b, north_m: 150, east_m: 100}]
