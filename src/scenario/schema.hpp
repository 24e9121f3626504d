// The scenario schema (schema.cpp): a Scenario read from a YAML tree, every value checked.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "iceplan/scenario.hpp"
#include "scenario/yaml_reader.hpp"
#include "spelling.hpp"

namespace iceplan {

// Throws ScenarioError on the first problem of form found (the values are validate()'s).
// `target_entries`, when given, receives for each target the key path of the entry it was read
// from: targets[2], targets[3].grid, or targets_from.
Scenario read_scenario(const Value& root, std::vector<std::string>* target_entries = nullptr);

// quadratic, norm, exponential, uncertainty: the spellings of objective.kind, in this order.
std::span<const Spelling<ObjectiveKind>> objective_kind_spellings();

}  // namespace iceplan
