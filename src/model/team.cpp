#include "iceplan/team.hpp"

#include <cmath>
#include <stdexcept>

#include "iceplan/dynamics.hpp"

namespace iceplan {

Scenario uav_scenario(const Scenario& scenario, int uav) {
  if (scenario.team.empty()) {
    if (uav != 0) throw std::invalid_argument("uav_scenario: a one-UAV scenario has UAV 0 only");
    return scenario;
  }
  const TeamUav& member = scenario.team.at(static_cast<std::size_t>(uav));
  Scenario alone = scenario;
  alone.start = member.start;
  alone.bounds = member.bounds;
  alone.team.clear();
  alone.separation_m = 0.0;
  alone.output_dir = scenario.output_dir + "/" + member.name;
  if (alone.geo && member.altitude_m) alone.geo->altitude_m = *member.altitude_m;
  return alone;
}

Solution uav_solution(const Solution& plan, int uav) {
  if (plan.team.empty()) {
    if (uav != 0) throw std::invalid_argument("uav_solution: a one-UAV plan has UAV 0 only");
    return plan;
  }
  const UavPlan& part = plan.team.at(static_cast<std::size_t>(uav));
  Solution alone = plan;
  alone.team.clear();
  alone.states = part.states;
  alone.inputs = part.inputs;
  alone.route = part.route;
  alone.route_start_inputs = part.route_start_inputs;
  if (!part.route) alone.route_start_mesh = Mesh{};
  return alone;
}

namespace {

struct Position {
  double north_m;
  double east_m;
};

// The uncertainty rates of every target with the observations of every UAV summed.
Eigen::VectorXd team_uncertainty_rates(const ContinuousModel& model, double t_s,
                                       const Eigen::VectorXd& uncertainty,
                                       const std::vector<Position>& uavs) {
  Eigen::VectorXd rates(uncertainty.size());
  for (Eigen::Index t = 0; t < uncertainty.size(); ++t) {
    const TargetMotion& target = model.targets[static_cast<std::size_t>(t)];
    const UncertaintyModel& c = target.uncertainty;
    double beta = 0.0;
    for (const Position& p : uavs) {
      beta += c.b * std::exp(-c.k * smoothed_distance(p.north_m, p.east_m, target.north_at(t_s),
                                                       target.east_at(t_s)));
    }
    rates[t] = uncertainty[t] * (c.alpha - beta) + c.gamma;
  }
  return rates;
}

Position position_at(const Trajectory& flight, Eigen::Index row) {
  return {flight.states(row, state::kNorth), flight.states(row, state::kEast)};
}

// The cubic Hermite interpolant's midpoint between two step boundaries: (p0 + p1) / 2 +
// h (v0 - v1) / 8, v the ground velocity of each.
Position hermite_midpoint(const Trajectory& flight, Eigen::Index row, double h_s, const Wind& wind) {
  const auto velocity = [&](Eigen::Index r) {
    const double speed = flight.states(r, state::kSpeed), heading = flight.states(r, state::kHeading);
    return Position{speed * std::cos(heading) + wind.north_mps,
                    speed * std::sin(heading) + wind.east_mps};
  };
  const Position p0 = position_at(flight, row), p1 = position_at(flight, row + 1);
  const Position v0 = velocity(row), v1 = velocity(row + 1);
  return {0.5 * (p0.north_m + p1.north_m) + h_s / 8.0 * (v0.north_m - v1.north_m),
          0.5 * (p0.east_m + p1.east_m) + h_s / 8.0 * (v0.east_m - v1.east_m)};
}

}  // namespace

std::vector<Trajectory> fly_team(const Scenario& scenario, const std::vector<Eigen::MatrixXd>& inputs,
                                 const Mesh& mesh, int substeps) {
  const int n = scenario.num_uavs();
  if (static_cast<int>(inputs.size()) != n) {
    throw std::invalid_argument("fly_team: expected the inputs of every UAV");
  }
  const ContinuousModel model = planner_model(scenario);
  ContinuousModel kinematics = model;
  kinematics.targets.clear();
  std::vector<Trajectory> flights;
  for (int uav = 0; uav < n; ++uav) {
    const Scenario alone = uav_scenario(scenario, uav);
    const Eigen::VectorXd x0 = start_state(alone, 0);
    flights.push_back(
        simulate_inputs(kinematics, x0, inputs[static_cast<std::size_t>(uav)], mesh, substeps));
  }
  const auto K = static_cast<Eigen::Index>(model.targets.size());
  const Eigen::Index rows = flights.front().states.rows();
  Eigen::MatrixXd uncertainty(rows, K);
  for (Eigen::Index t = 0; t < K; ++t) {
    uncertainty(0, t) = model.targets[static_cast<std::size_t>(t)].uncertainty.initial;
  }
  std::vector<Position> at_start(static_cast<std::size_t>(n)), at_mid(at_start), at_end(at_start);
  for (Eigen::Index row = 0; row + 1 < rows; ++row) {
    const double t0 = flights.front().t_s[static_cast<std::size_t>(row)];
    const double t1 = flights.front().t_s[static_cast<std::size_t>(row + 1)];
    const double h = t1 - t0, tm = t0 + 0.5 * h;
    for (int uav = 0; uav < n; ++uav) {
      const Trajectory& flight = flights[static_cast<std::size_t>(uav)];
      at_start[static_cast<std::size_t>(uav)] = position_at(flight, row);
      at_mid[static_cast<std::size_t>(uav)] = hermite_midpoint(flight, row, h, model.wind);
      at_end[static_cast<std::size_t>(uav)] = position_at(flight, row + 1);
    }
    const Eigen::VectorXd u = uncertainty.row(row).transpose();
    const Eigen::VectorXd k1 = team_uncertainty_rates(model, t0, u, at_start);
    const Eigen::VectorXd k2 = team_uncertainty_rates(model, tm, u + 0.5 * h * k1, at_mid);
    const Eigen::VectorXd k3 = team_uncertainty_rates(model, tm, u + 0.5 * h * k2, at_mid);
    const Eigen::VectorXd k4 = team_uncertainty_rates(model, t1, u + h * k3, at_end);
    uncertainty.row(row + 1) = (u + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)).transpose();
  }
  for (Trajectory& flight : flights) {
    Eigen::MatrixXd states(rows, state::kNumUav + K);
    states.leftCols(state::kNumUav) = flight.states;
    states.rightCols(K) = uncertainty;
    flight.states = std::move(states);
  }
  return flights;
}

}  // namespace iceplan
