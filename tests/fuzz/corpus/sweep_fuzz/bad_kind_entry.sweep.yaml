# Bad sweep file for batch_test: an objective entry with an unknown key
base: base_small.yaml
axes:
  objective.kind:
    - quadratic
    - {kind: norm, weight: {target: 1, accel: 1, bank: 1}}
