# Zones as target grids (issue 6, thesis 4.9.3 and 5.1: "was 2x2 the limit?"): the uncertainty
# objective of row B15 (k = 0.03, gamma = 150, W_T = 10, W_a = 1, W_r = 0.1, 60 segments of 1 s)
# over square grids of 2x2 and 3x3 points with spacings 25, 50, 75 and 100 m, the grid's first
# point at (100, 100) m as in B13-B15. 8 runs. The yardstick answers the question: how many grid
# points are overflown within 5 m, and the total uncertainty left.
# Run:  iceplan batch scenarios/sweeps/grid_spacing.sweep.yaml
base: base_small.yaml
output: out/sweeps/grid_spacing
axes:
  targets:
    2x2_25m: [{grid: {origin_north_m: 100.0, origin_east_m: 100.0, rows: 2, cols: 2, spacing_m: 25.0, name_prefix: g}}]
    2x2_50m: [{grid: {origin_north_m: 100.0, origin_east_m: 100.0, rows: 2, cols: 2, spacing_m: 50.0, name_prefix: g}}]
    2x2_75m: [{grid: {origin_north_m: 100.0, origin_east_m: 100.0, rows: 2, cols: 2, spacing_m: 75.0, name_prefix: g}}]
    2x2_100m: [{grid: {origin_north_m: 100.0, origin_east_m: 100.0, rows: 2, cols: 2, spacing_m: 100.0, name_prefix: g}}]
    3x3_25m: [{grid: {origin_north_m: 100.0, origin_east_m: 100.0, rows: 3, cols: 3, spacing_m: 25.0, name_prefix: g}}]
    3x3_50m: [{grid: {origin_north_m: 100.0, origin_east_m: 100.0, rows: 3, cols: 3, spacing_m: 50.0, name_prefix: g}}]
    3x3_75m: [{grid: {origin_north_m: 100.0, origin_east_m: 100.0, rows: 3, cols: 3, spacing_m: 75.0, name_prefix: g}}]
    3x3_100m: [{grid: {origin_north_m: 100.0, origin_east_m: 100.0, rows: 3, cols: 3, spacing_m: 100.0, name_prefix: g}}]
overflight_radius_m: 5.0
sort: uncertainty_integral_total_s
