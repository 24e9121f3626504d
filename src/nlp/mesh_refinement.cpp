#include "nlp/mesh_refinement.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "iceplan/dynamics.hpp"
#include "iceplan/team.hpp"

namespace iceplan {
namespace {

// The UAV alone in the planner's model: positions, speed and heading do not depend on the
// uncertainty states.
ContinuousModel uav_model(const Scenario& scenario) {
  ContinuousModel model = planner_model(scenario);
  model.targets.clear();
  return model;
}

Eigen::VectorXd uav_states(const Solution& plan, int node) {
  return plan.states.row(node).leftCols(state::kNumUav).transpose();
}

double heading_difference(double a, double b) {
  const double d = std::remainder(a - b, 2.0 * std::numbers::pi);
  return std::abs(d);
}

}  // namespace

std::vector<SegmentError> segment_errors(const Scenario& scenario, const Solution& plan,
                                         int substeps) {
  if (!plan.team.empty()) {  // each segment's worst over the UAVs
    std::vector<SegmentError> worst;
    for (int uav = 0; uav < static_cast<int>(plan.team.size()); ++uav) {
      const std::vector<SegmentError> own =
          segment_errors(uav_scenario(scenario, uav), uav_solution(plan, uav), substeps);
      if (worst.empty()) {
        worst = own;
        continue;
      }
      for (std::size_t s = 0; s < own.size(); ++s) {
        if (own[s].contribution_m > worst[s].contribution_m) worst[s] = own[s];
      }
    }
    return worst;
  }
  const ContinuousModel model = uav_model(scenario);
  const FirstOrderHoldFlight flight(model, plan.inputs, plan.mesh, plan.mesh.duration_s(), 0.0,
                                    substeps);
  const double end_s = plan.mesh.duration_s();
  std::vector<SegmentError> errors(static_cast<std::size_t>(plan.num_segments));
  for (int s = 0; s < plan.num_segments; ++s) {
    Eigen::VectorXd x = uav_states(plan, s);
    for (int k = 0; k < substeps; ++k) x = flight.step(s * substeps + k, x);
    const Eigen::VectorXd planned = uav_states(plan, s + 1);
    SegmentError& e = errors[static_cast<std::size_t>(s)];
    e.position_m = std::hypot(x[state::kNorth] - planned[state::kNorth],
                              x[state::kEast] - planned[state::kEast]);
    e.speed_mps = std::abs(x[state::kSpeed] - planned[state::kSpeed]);
    e.heading_rad = heading_difference(x[state::kHeading], planned[state::kHeading]);
    const double left_s = end_s - plan.mesh.time_s(s + 1);
    e.contribution_m =
        e.position_m + left_s * (e.speed_mps + planned[state::kSpeed] * e.heading_rad);
  }
  return errors;
}

double flown_deviation_m(const Scenario& scenario, const Solution& plan) {
  if (!plan.team.empty()) {
    double worst = 0.0;
    for (int uav = 0; uav < static_cast<int>(plan.team.size()); ++uav) {
      worst =
          std::max(worst, flown_deviation_m(uav_scenario(scenario, uav), uav_solution(plan, uav)));
    }
    return worst;
  }
  const Trajectory flown =
      simulate_inputs(uav_model(scenario), uav_states(plan, 0), plan.inputs, plan.mesh);
  return max_position_deviation(flown, plan);
}

std::vector<int> segments_below_separation(const Scenario& scenario, const Solution& plan,
                                           int substeps) {
  std::vector<int> segments;
  if (plan.team.size() < 2 || !(scenario.separation_m > 0.0)) return segments;
  std::vector<Eigen::MatrixXd> inputs;
  for (const UavPlan& part : plan.team) inputs.push_back(part.inputs);
  const std::vector<Trajectory> flights = fly_team(scenario, inputs, plan.mesh, substeps);
  for (int row : rows_below_separation(scenario, flights)) {
    const int segment = std::min((row - 1) / substeps, plan.num_segments - 1);
    if (segments.empty() || segments.back() != segment) segments.push_back(segment);
  }
  return segments;
}

std::vector<int> refinement_pieces(const std::vector<SegmentError>& errors,
                                   double flown_deviation_m, double tolerance_m, int max_pieces) {
  std::vector<int> pieces(errors.size(), 1);
  if (!(flown_deviation_m > tolerance_m) || errors.empty()) return pieces;
  double total = 0.0;
  for (const SegmentError& e : errors) total += e.contribution_m;
  if (!(total > 0.0)) return pieces;
  // The contributions are an upper bound (their errors partly cancel); the measured deviation
  // says how much of the total must go.
  const double reduction = flown_deviation_m / (kRefinementTarget * tolerance_m);
  const double share = total / reduction / static_cast<double>(errors.size());
  for (std::size_t s = 0; s < errors.size(); ++s) {
    const double over = errors[s].contribution_m / share;
    if (over <= 1.0) continue;
    const double n = std::ceil(std::pow(over, 1.0 / kRefinementOrder) - 1e-12);
    pieces[s] = static_cast<int>(std::clamp(n, 1.0, static_cast<double>(max_pieces)));
  }
  return pieces;
}

}  // namespace iceplan
