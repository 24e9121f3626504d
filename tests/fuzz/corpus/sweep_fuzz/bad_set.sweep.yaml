# Bad sweep file for batch_test: a bad value in set:
base: base_small.yaml
set:
  solver.tol: 0
axes:
  horizon.segments: [10]
