# A uavs axis for sweep_test: the base's UAV as teams of 1, 2 and 3, 25 m apart.
base: base_small.yaml
separation_m: 25.0
set: {objective.kind: uncertainty, objective.weights: {target: 10.0, accel: 1.0, bank: 0.1}}
axes:
  uavs: [1, 2, 3]
