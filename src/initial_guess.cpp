#include "iceplan/initial_guess.hpp"

#include "iceplan/dynamics.hpp"

namespace iceplan {
namespace {
constexpr int kSubstepsPerSegment = 10;
}

Eigen::VectorXd straight_flight_guess(const Scenario& scenario, const Layout& layout) {
  const ContinuousModel model = planner_model(scenario);
  const double T = scenario.horizon.segment_length_s;
  const double h = T / kSubstepsPerSegment;
  const Input level{};
  Eigen::VectorXd z = Eigen::VectorXd::Zero(layout.num_variables());
  Eigen::VectorXd x = start_state(scenario, layout.num_modelled_targets());
  for (int j = 0; j < layout.num_nodes(); ++j) {
    if (j > 0) {
      for (int k = 0; k < kSubstepsPerSegment; ++k) {
        x = rk4_step(model, (j - 1) * T + k * h, h, x, level, level);
      }
    }
    for (int i = 0; i < layout.num_states(); ++i) z[layout.state(j, i)] = x[i];
  }
  return z;
}

Eigen::VectorXd initial_guess(const Scenario& scenario, const Layout& layout) {
  switch (scenario.initial_guess) {
    case InitialGuessKind::kStraight:
      return straight_flight_guess(scenario, layout);
    case InitialGuessKind::kCollocation:
      break;  // TODO(issue 6): implicit Hermite-Simpson straight flight
  }
  return straight_flight_guess(scenario, layout);
}

}  // namespace iceplan
