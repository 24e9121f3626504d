// What the online planner's tests share: the scenarios of tests/data/mpc/, the flown path's row
// at a time, a plan's held input, and the checks every completed flight passes.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "iceplan/mpc.hpp"
#include "iceplan/scenario.hpp"

namespace iceplan::testing {

// Time stamps of the flown path are sums of multiples of T/10: equal within rounding.
inline constexpr double kTimeTolerance_s = 1e-9;

inline std::string data_file(const std::string& name) {
  return std::string(ICEPLAN_TEST_DATA_DIR) + "/mpc/" + name;
}

// tests/data/mpc/<name> with `--set`-style overrides.
inline Scenario load(const std::string& name, const std::vector<std::string>& overrides = {}) {
  std::vector<Override> parsed;
  for (const std::string& text : overrides) parsed.push_back(parse_override(text));
  return load_scenario(data_file(name), parsed);
}

// The row of the flown path at flight time t (every step start and node time is a row).
inline Eigen::Index row_at(const Trajectory& path, double t_s) {
  for (std::size_t k = 0; k < path.t_s.size(); ++k) {
    if (std::abs(path.t_s[k] - t_s) < kTimeTolerance_s) return static_cast<Eigen::Index>(k);
  }
  ADD_FAILURE() << "no flown row at t = " << t_s << " s";
  return 0;
}

// A plan's input tau seconds after its node 0: linear between nodes (first-order hold), zero
// past the last node (the fallback's "zero beyond its horizon").
inline Input held_input(const Eigen::MatrixXd& inputs, double segment_length_s, double tau_s) {
  const double position = tau_s / segment_length_s;
  const auto last = static_cast<double>(inputs.rows() - 1);
  if (position > last + 1e-9) return {};
  const int s =
      std::min(static_cast<int>(std::floor(position + 1e-9)), static_cast<int>(inputs.rows()) - 2);
  const double w = std::clamp(position - s, 0.0, 1.0);
  return {(1.0 - w) * inputs(s, 0) + w * inputs(s + 1, 0),
          (1.0 - w) * inputs(s, 1) + w * inputs(s + 1, 1)};
}

inline void expect_flight_completed(const Scenario& scenario, const MpcResult& result) {
  const MpcSettings& mpc = *scenario.mpc;
  const int steps = static_cast<int>(std::ceil(mpc.duration_s / mpc.replan_every_s - 1e-9));
  EXPECT_EQ(result.summary.steps, steps);
  ASSERT_EQ(result.log.size(), static_cast<std::size_t>(steps));
  ASSERT_FALSE(result.flown.t_s.empty());
  EXPECT_NEAR(result.flown.t_s.back(), mpc.duration_s, kTimeTolerance_s);
  EXPECT_NEAR(result.summary.duration_s, mpc.duration_s, kTimeTolerance_s);
  EXPECT_TRUE(result.flown.states.allFinite());
  EXPECT_TRUE(result.flown.inputs.allFinite());
}

}  // namespace iceplan::testing
