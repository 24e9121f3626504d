# Bad sweep file for batch_test: no base scenario
axes:
  horizon.segments: [10]
