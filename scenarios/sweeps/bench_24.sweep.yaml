# The benchmark sweep of scripts/bench_batch.sh: 24 runs (4 objectives x 2 target sets x
# 3 horizons), each a solve of a fraction of a second to about a second.
base: ../thesis/b06_quadratic_4targets_exact.yaml
output: out/sweeps/bench_24
axes:
  objective.kind: [quadratic, norm, exponential, uncertainty]
  targets:
    t1: [{name: t00, north_m: 100.0, east_m: 100.0}]
    t2: [{name: t00, north_m: 100.0, east_m: 100.0}, {name: t01, north_m: 100.0, east_m: 150.0}]
  horizon.segments: [20, 30, 40]
