// Scenarios built in code for tests, following docs/formulation.md's reference rows, so that
// tests of the NLP do not depend on the YAML loader.
#pragma once

#include <string>

#include "iceplan/scenario.hpp"

namespace iceplan::testing {

inline Target make_target(std::string name, double north_m, double east_m, double k = 0.05,
                          double gamma = 100.0) {
  Target t;
  t.name = std::move(name);
  t.north_m = north_m;
  t.east_m = east_m;
  t.uncertainty = UncertaintyModel{0.0, 5.0, k, gamma, 100.0};
  return t;
}

// Start (0, 0, 11.2, 1.0), thesis bounds, `num_targets` of the 2x2 grid {100,150}^2.
inline Scenario small_scenario(ObjectiveKind kind, int segments, int num_targets,
                               double segment_length_s = 1.0) {
  Scenario s;
  s.name = "test";
  s.horizon.segments = segments;
  s.horizon.segment_length_s = segment_length_s;
  s.start = {0.0, 0.0, 11.2, 1.0};
  const double grid[4][2] = {{100, 100}, {100, 150}, {150, 100}, {150, 150}};
  for (int t = 0; t < num_targets; ++t) {
    std::string name = "t";  // not "t" + ...: GCC 12 -Wrestrict false positive (PR 105329)
    name += std::to_string(t);
    s.targets.push_back(make_target(name, grid[t % 4][0] + 50.0 * (t / 4), grid[t % 4][1], 0.02));
  }
  s.objective.kind = kind;
  s.objective.weights = {10.0, 1.0, 0.1};
  s.output_dir = "out/test";
  return s;
}

// A keep-in zone "radio" centred on the vessel, as the loader makes one from `centre: vessel`.
inline Zone radio_range(const Vessel& vessel, double radius_m, double margin_m) {
  Zone radio;
  radio.name = "radio";
  radio.kind = ZoneKind::kKeepIn;
  radio.centred_on_vessel = true;
  radio.north_m = vessel.north_m, radio.east_m = vessel.east_m;
  radio.drift_north_mps = vessel.velocity_north_mps();
  radio.drift_east_mps = vessel.velocity_east_mps();
  radio.radius_m = radius_m, radio.margin_m = margin_m;
  return radio;
}

// Zones of both kinds (one static keep-out just off the start's path, one keep-in drifting
// with the vessel) and a recovery at the vessel: every path row the NLP has, for the
// derivative tests. The start (0, 0) lies on the allowed side of each.
inline Scenario with_zones(Scenario s) {
  s.vessel = Vessel{-20.0, 10.0, 2.5, 0.4};
  Zone out;
  out.name = "ship";
  out.kind = ZoneKind::kKeepOut;
  out.north_m = 12.0, out.east_m = 22.0, out.radius_m = 8.0, out.margin_m = 1.0;
  s.zones = {out, radio_range(*s.vessel, 400.0, 20.0)};
  s.recovery = Recovery{};
  s.recovery->radius_m = 30.0;
  return s;
}

// The scenario's UAV and one or two more as a team (uavs:), the others starting 30 m off and at
// other speeds and headings; every pair held `separation_m` apart (closer than the starts: the
// rows ramp up from the start distance).
inline Scenario with_team(Scenario s, int num_uavs, double separation_m) {
  const UavState starts[3] = {s.start, {-25.0, 15.0, 12.5, 0.7}, {15.0, -25.0, 13.5, 1.3}};
  const char* names[3] = {"uav-a", "uav-b", "uav-c"};
  for (int u = 0; u < num_uavs; ++u) s.team.push_back({names[u], starts[u], s.bounds, {}});
  s.separation_m = separation_m;
  return s;
}

// docs/formulation.md row B2: quadratic, T1, S = 30, T = 1, weights (10, 120, 5).
inline Scenario row_b2() {
  Scenario s = small_scenario(ObjectiveKind::kQuadratic, 30, 0);
  s.name = "b02";
  s.targets.push_back(make_target("berg-a", 100, 100));
  s.objective.weights = {10.0, 120.0, 5.0};
  return s;
}

// docs/formulation.md row B9: uncertainty, T1, S = 30, T = 1, weights (100, 10, 1), k = 0.05.
inline Scenario row_b9() {
  Scenario s = small_scenario(ObjectiveKind::kUncertainty, 30, 0);
  s.name = "b09";
  s.targets.push_back(make_target("berg-a", 100, 100, 0.05, 100.0));
  s.objective.weights = {100.0, 10.0, 1.0};
  return s;
}

}  // namespace iceplan::testing
