# Bad sweep file for batch_test: the same value twice (the run folders would clash)
base: base_small.yaml
axes:
  uncertainty.k: [0.02, 0.03, 0.02]
