# One, two and three UAVs launched from the same point over field row F02 (four bergs over 1 km,
# 2 minutes), on one yardstick: a `uavs` axis makes each run's team from the base's `uav:`
# (named uav-1, uav-2, ...), kept `separation_m` apart; summary.csv counts each berg once.
base: ../field/f02_four_bergs_1km_2min_t2.yaml
output: out/sweeps/team_sizes
separation_m: 30.0
axes:
  uavs: [1, 2, 3]
