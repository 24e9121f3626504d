// The parts of summary.json that `iceplan solve` and `iceplan mpc` share (docs/outputs.md):
// what was planned (scenario, objective, horizon, start), the yardstick per target, and the
// world the plan was made for (wind, planner assumptions, geo-reference). One writer, so the
// two files cannot drift apart and tools read both with the same code.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "iceplan/report.hpp"
#include "iceplan/scenario.hpp"

namespace iceplan {

// iceplan_version, scenario, scenario_file, objective, weights, hessian, horizon, start.
nlohmann::json scenario_summary_json(const Scenario& scenario);

// Adds targets (each target's position and drift with its yardstick values), wind, planner
// and, when the scenario is geo-referenced, geo.
void add_targets_and_world_json(nlohmann::json& summary, const Scenario& scenario,
                                const std::vector<TargetReport>& targets);

}  // namespace iceplan
