# Two radii of the keep-out circle of base_zones.yaml: the batch tests' sweep over zones.
base: base_zones.yaml
axes:
  zones[0].radius_m: [6.0, 10.0]
overflight_radius_m: 5.0
sort: zone_floe_min_clearance_m
