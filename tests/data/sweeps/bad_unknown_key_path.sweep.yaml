# Bad sweep file for batch_test: a misspelt scenario key as an axis
base: base_small.yaml
axes:
  objective.kind: [quadratic, norm]
  horizon.segmets: [10, 20]
