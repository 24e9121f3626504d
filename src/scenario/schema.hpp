// The scenario schema (schema.cpp): a Scenario read from a YAML tree, every value checked.
#pragma once

#include <span>

#include "iceplan/scenario.hpp"
#include "scenario/yaml_reader.hpp"
#include "spelling.hpp"

namespace iceplan {

// Throws ScenarioError on the first problem found.
Scenario read_scenario(const Value& root);

// quadratic, norm, exponential, uncertainty: the spellings of objective.kind, in this order.
std::span<const Spelling<ObjectiveKind>> objective_kind_spellings();

}  // namespace iceplan
