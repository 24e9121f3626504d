# Bad sweep file for batch_test: a team of four (uavs: 1 to 3)
base: base_small.yaml
axes:
  uavs: [1, 4]
