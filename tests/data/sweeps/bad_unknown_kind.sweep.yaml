# Bad sweep file for batch_test: a misspelt objective kind
base: base_small.yaml
axes:
  objective.kind:
    - quadratic
    - normal
