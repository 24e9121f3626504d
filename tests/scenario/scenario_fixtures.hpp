// What the scenario loader's tests share: the smallest valid scenario, loading it with --set
// overrides, and catching the ScenarioError a load throws.
#pragma once

#include <gtest/gtest.h>

#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "iceplan/errors.hpp"
#include "iceplan/scenario.hpp"

namespace iceplan::testing {

inline std::string data_path(const std::string& name) {
  return std::string(ICEPLAN_TEST_DATA_DIR) + "/" + name;
}

inline double degrees(double value) { return value * std::numbers::pi / 180.0; }

// The smallest valid scenario: every optional section absent.
inline constexpr const char* kMinimal = R"(name: minimal
horizon: {segments: 30, segment_length_s: 1.0}
uav:
  start: {north_m: 0.0, east_m: 0.0, speed_mps: 11.2, heading_rad: 1.0}
targets:
  - {name: berg-a, north_m: 100.0, east_m: 100.0}
objective:
  kind: uncertainty
  weights: {target: 100.0, accel: 10.0, bank: 1.0}
)";

template <typename F>
inline std::optional<ScenarioError> error_of(F&& load) {
  try {
    load();
  } catch (const ScenarioError& error) {
    return error;
  }
  ADD_FAILURE() << "expected a ScenarioError";
  return std::nullopt;
}

inline std::optional<ScenarioError> text_error(const std::string& text,
                                               const std::vector<std::string>& sets = {}) {
  std::vector<Override> overrides;
  for (const std::string& set : sets) overrides.push_back(parse_override(set));
  return error_of([&] { load_scenario_text(text, "inline.yaml", overrides); });
}

inline Scenario load_minimal(const std::vector<std::string>& sets) {
  std::vector<Override> overrides;
  for (const std::string& set : sets) overrides.push_back(parse_override(set));
  return load_scenario_text(kMinimal, "inline.yaml", overrides);
}

inline const IpoptOption* find_option(const SolverSettings& solver, const std::string& name) {
  for (const IpoptOption& option : solver.ipopt) {
    if (option.name == name) return &option;
  }
  return nullptr;
}

}  // namespace iceplan::testing
