# Bad sweep file for batch_test: a base scenario that does not exist
base: no_such_scenario.yaml
axes:
  horizon.segments: [10]
