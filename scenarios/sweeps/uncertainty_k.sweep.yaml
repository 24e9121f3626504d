# Robustness of the uncertainty objective to its model parameter k (thesis 4.9.4): two targets
# (row B10), k in {0.02, 0.03, 0.05}, 30 and 60 segments. Note that k is also the yardstick's
# model, so the uncertainty columns of different k are on different scales; compare the
# distances and overflights across k, and the uncertainty within one k. 6 runs.
# Run:  iceplan batch scenarios/sweeps/uncertainty_k.sweep.yaml
base: ../thesis/b10_uncertainty_2targets_k003.yaml
output: out/sweeps/uncertainty_k
axes:
  uncertainty.k: [0.02, 0.03, 0.05]
  horizon.segments: [30, 60]
sort: min_distance_worst_m
