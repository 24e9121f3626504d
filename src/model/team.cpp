#include "iceplan/team.hpp"

#include <cmath>
#include <limits>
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
    const double target_t_s = t_s + model.time_offset_s;
    const double north = target.north_at(target_t_s), east = target.east_at(target_t_s);
    double beta = 0.0;
    for (const Position& p : uavs) {
      beta += c.b * std::exp(-c.k * smoothed_distance(p.north_m, p.east_m, north, east));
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
Position hermite_midpoint(const Trajectory& flight, Eigen::Index row, double h_s,
                          const Wind& wind) {
  const auto velocity = [&](Eigen::Index r) {
    const double speed = flight.states(r, state::kSpeed),
                 heading = flight.states(r, state::kHeading);
    return Position{speed * std::cos(heading) + wind.north_mps,
                    speed * std::sin(heading) + wind.east_mps};
  };
  const Position p0 = position_at(flight, row), p1 = position_at(flight, row + 1);
  const Position v0 = velocity(row), v1 = velocity(row + 1);
  return {0.5 * (p0.north_m + p1.north_m) + h_s / 8.0 * (v0.north_m - v1.north_m),
          0.5 * (p0.east_m + p1.east_m) + h_s / 8.0 * (v0.east_m - v1.east_m)};
}

Eigen::VectorXd kinematic_state(const UavState& start) {
  Eigen::VectorXd x(state::kNumUav);
  x << start.north_m, start.east_m, start.speed_mps, start.heading_rad;
  return x;
}

}  // namespace

std::vector<Trajectory> fly_team(const Scenario& scenario,
                                 const std::vector<Eigen::MatrixXd>& inputs, const Mesh& mesh,
                                 int substeps) {
  return fly_team(scenario, planner_model(scenario), inputs, mesh, substeps);
}

ContinuousModel kinematics_of(const ContinuousModel& model) {
  ContinuousModel kinematics = model;
  kinematics.targets.clear();
  return kinematics;
}

Eigen::MatrixXd team_uncertainty_along(const ContinuousModel& model,
                                       const std::vector<Trajectory>& flights,
                                       const Eigen::VectorXd& initial) {
  const auto n = flights.size();
  const auto K = static_cast<Eigen::Index>(model.targets.size());
  if (n == 0 || initial.size() != K) {
    throw std::invalid_argument("team_uncertainty_along: expected flights and every target's U");
  }
  const Eigen::Index rows = flights.front().states.rows();
  for (const Trajectory& flight : flights) {
    if (flight.states.rows() != rows) {
      throw std::invalid_argument("team_uncertainty_along: flights sampled at different times");
    }
  }
  Eigen::MatrixXd uncertainty(rows, K);
  if (rows == 0) return uncertainty;
  uncertainty.row(0) = initial.transpose();
  std::vector<Position> at_start(n), at_mid(n), at_end(n);

  for (Eigen::Index row = 0; row + 1 < rows; ++row) {
    const double t0 = flights.front().t_s[static_cast<std::size_t>(row)];
    const double t1 = flights.front().t_s[static_cast<std::size_t>(row + 1)];
    const double h = t1 - t0, tm = t0 + 0.5 * h;
    for (std::size_t uav = 0; uav < n; ++uav) {
      at_start[uav] = position_at(flights[uav], row);
      at_mid[uav] = hermite_midpoint(flights[uav], row, h, model.wind);
      at_end[uav] = position_at(flights[uav], row + 1);
    }
    const Eigen::VectorXd u = uncertainty.row(row).transpose();
    const Eigen::VectorXd k1 = team_uncertainty_rates(model, t0, u, at_start);
    const Eigen::VectorXd k2 = team_uncertainty_rates(model, tm, u + 0.5 * h * k1, at_mid);
    const Eigen::VectorXd k3 = team_uncertainty_rates(model, tm, u + 0.5 * h * k2, at_mid);
    const Eigen::VectorXd k4 = team_uncertainty_rates(model, t1, u + h * k3, at_end);
    uncertainty.row(row + 1) = (u + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)).transpose();
  }
  return uncertainty;
}

std::vector<Trajectory> fly_team_from(const ContinuousModel& model,
                                      const std::vector<Eigen::VectorXd>& starts,
                                      const Eigen::VectorXd& uncertainty,
                                      const std::vector<Eigen::MatrixXd>& inputs, const Mesh& mesh,
                                      int substeps, double start_time_s) {
  if (starts.size() != inputs.size() || starts.empty()) {
    throw std::invalid_argument("fly_team: expected the start and the inputs of every UAV");
  }
  const ContinuousModel kinematics = kinematics_of(model);
  std::vector<Trajectory> flights;
  for (std::size_t uav = 0; uav < starts.size(); ++uav) {
    flights.push_back(simulate_inputs(kinematics, starts[uav].head(state::kNumUav), inputs[uav],
                                      mesh, substeps, start_time_s));
  }
  const Eigen::MatrixXd team_u = team_uncertainty_along(model, flights, uncertainty);
  for (Trajectory& flight : flights) {
    Eigen::MatrixXd states(team_u.rows(), state::kNumUav + team_u.cols());
    states << flight.states, team_u;
    flight.states = std::move(states);
  }
  return flights;
}

std::vector<Trajectory> fly_team(const Scenario& scenario, const ContinuousModel& model,
                                 const std::vector<Eigen::MatrixXd>& inputs, const Mesh& mesh,
                                 int substeps) {
  const int n = scenario.num_uavs();
  if (static_cast<int>(inputs.size()) != n) {
    throw std::invalid_argument("fly_team: expected the inputs of every UAV");
  }
  std::vector<Eigen::VectorXd> starts;
  for (const TeamUav& member : scenario.team) starts.push_back(kinematic_state(member.start));

  Eigen::VectorXd uncertainty(static_cast<Eigen::Index>(model.targets.size()));
  for (Eigen::Index t = 0; t < uncertainty.size(); ++t) {
    uncertainty[t] = model.targets[static_cast<std::size_t>(t)].uncertainty.initial;
  }
  return fly_team_from(model, starts, uncertainty, inputs, mesh, substeps);
}

namespace {

// How far two UAVs can have parted since the start: one turning away at the bank bound from the
// slower start speed, the other flying straight on (so that a third can turn the other way):
// R (1 - cos wt) until the half turn, then at least V more each second.
struct Parting {
  double start_distance_m;
  double parted_m;
};

Parting parting(const Scenario& scenario, int a, int b, double t_s) {
  const TeamUav& first = scenario.team.at(static_cast<std::size_t>(a));
  const TeamUav& second = scenario.team.at(static_cast<std::size_t>(b));
  const double start_distance = std::hypot(first.start.north_m - second.start.north_m,
                                           first.start.east_m - second.start.east_m);
  const double speed = std::min(first.start.speed_mps, second.start.speed_mps);
  const auto tightest_bank = [](const UavBounds& bounds) {
    return std::min(std::abs(bounds.bank_min_rad), std::abs(bounds.bank_max_rad));
  };
  const double bank = std::min(tightest_bank(first.bounds), tightest_bank(second.bounds));
  const double turn_rate = kGravity_mps2 * std::tan(bank) / speed;
  const double turn_radius = speed / turn_rate;
  const double angle = turn_rate * t_s;
  const double parted = angle <= M_PI ? turn_radius * (1.0 - std::cos(angle))
                                      : 2.0 * turn_radius + speed * (t_s - M_PI / turn_rate);
  return {start_distance, parted};
}

// The yardstick asks for half of that parting, the plan for three quarters (and the margin).
constexpr double kYardstickParting = 0.5;
constexpr double kPlannedParting = 0.75;

}  // namespace

double separation_radius_m(const Scenario& scenario, int a, int b, double t_s) {
  const Parting p = parting(scenario, a, b, t_s);
  if (p.start_distance_m >= scenario.separation_m) return scenario.separation_m;
  return std::min(scenario.separation_m, p.start_distance_m + kYardstickParting * p.parted_m);
}

double planned_separation_radius_m(const Scenario& scenario, int a, int b, double t_s) {
  const Parting p = parting(scenario, a, b, t_s);
  const double margin = kSeparationMarginDeviations * scenario.horizon.max_deviation_m;
  return std::min(separation_radius_m(scenario, a, b, t_s) + margin,
                  p.start_distance_m + kPlannedParting * p.parted_m);
}

TeamReport evaluate_team_plan(const Scenario& scenario, const Solution& solution,
                              double overflight_radius_m) {
  const int n = static_cast<int>(solution.team.size());
  if (n < 2 || n != scenario.num_uavs()) {
    throw std::invalid_argument("evaluate_team_plan: expected a team plan of the scenario's team");
  }
  const ContinuousModel scoring = scoring_model(scenario);
  std::vector<Eigen::MatrixXd> inputs;
  for (const UavPlan& part : solution.team) inputs.push_back(part.inputs);
  const std::vector<Trajectory> flights = fly_team(scenario, scoring, inputs, solution.mesh);
  TeamReport report = score_team_flights(scenario, flights, scoring.targets, overflight_radius_m);

  for (int uav = 0; uav < n; ++uav) {
    // Along the team's flight: the UAV's kinematics are its own rollout's, the U the team's.
    PlanReport own =
        evaluate_plan_along(uav_scenario(scenario, uav), uav_solution(solution, uav),
                            flights[static_cast<std::size_t>(uav)], overflight_radius_m);

    report.rk4_max_position_deviation_m =
        std::max(report.rk4_max_position_deviation_m, own.rk4_max_position_deviation_m);
    report.uavs.push_back(std::move(own));
  }

  bool all_routed = true;
  std::vector<Eigen::MatrixXd> start_inputs;
  for (const UavPlan& part : solution.team) {
    all_routed = all_routed && part.route_start_inputs.size() > 0;
    start_inputs.push_back(part.route_start_inputs);
  }
  if (all_routed) {
    const std::vector<Trajectory> start =
        fly_team(scenario, scoring, start_inputs, solution.route_start_mesh);
    report.route_start_uncertainty_integral =
        field_counts(score_sampled_path(start.front().t_s, start.front().states, scoring.targets,
                                        overflight_radius_m)
                         .targets)
            .uncertainty_integral;
  }
  return report;
}

TeamReport score_team_flights(const Scenario& scenario, const std::vector<Trajectory>& flights,
                              const std::vector<TargetMotion>& targets,
                              double overflight_radius_m) {
  const int n = static_cast<int>(flights.size());
  if (n != scenario.num_uavs()) {
    throw std::invalid_argument("score_team_flights: expected the flight of every UAV");
  }
  TeamReport report;
  // Each UAV's own approaches; the uncertainty along any of them is the team's.
  std::vector<PathScore> own;
  for (const Trajectory& flight : flights) {
    own.push_back(score_sampled_path(flight.t_s, flight.states, targets, overflight_radius_m));
  }
  for (std::size_t t = 0; t < targets.size(); ++t) {
    TeamTargetReport target;
    target.name = scenario.targets[t].name;
    target.uncertainty_integral = own.front().targets[t].uncertainty_integral;
    target.uncertainty_final = own.front().targets[t].uncertainty_final;
    for (int uav = 0; uav < n; ++uav) {
      const TargetReport& approach = own[static_cast<std::size_t>(uav)].targets[t];
      if (approach.observed) target.observed_by.push_back(uav);
      if (approach.overflights > 0) target.overflown_by.push_back(uav);
      target.flown_min_distance_m.push_back(approach.flown_min_distance_m);
    }
    report.observed += target.observed_by.empty() ? 0 : 1;
    report.overflown += target.overflown_by.empty() ? 0 : 1;
    report.uncertainty_integral += target.uncertainty_integral;
    report.targets.push_back(std::move(target));
  }
  report.min_separation_m = std::numeric_limits<double>::infinity();
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      const Trajectory& fa = flights[static_cast<std::size_t>(a)];
      const Trajectory& fb = flights[static_cast<std::size_t>(b)];
      for (Eigen::Index row = 0; row < fa.states.rows(); ++row) {
        const double t_s = fa.t_s[static_cast<std::size_t>(row)];
        const double d = std::hypot(fa.states(row, state::kNorth) - fb.states(row, state::kNorth),
                                    fa.states(row, state::kEast) - fb.states(row, state::kEast));
        if (d < report.min_separation_m) {
          report.min_separation_m = d;
          report.min_separation_t_s = t_s;
        }
      }
    }
  }
  report.separation_violated = !rows_below_separation(scenario, flights).empty();
  return report;
}

std::vector<int> rows_below_separation(const Scenario& scenario,
                                       const std::vector<Trajectory>& flights) {
  std::vector<int> rows;
  if (!(scenario.separation_m > 0.0)) return rows;
  const int n = static_cast<int>(flights.size());
  const Eigen::Index num_rows = n == 0 ? 0 : flights.front().states.rows();
  for (Eigen::Index row = 1; row < num_rows; ++row) {
    const double t_s = flights.front().t_s[static_cast<std::size_t>(row)];
    bool below = false;
    for (int a = 0; a < n && !below; ++a) {
      for (int b = a + 1; b < n && !below; ++b) {
        const Eigen::MatrixXd& sa = flights[static_cast<std::size_t>(a)].states;
        const Eigen::MatrixXd& sb = flights[static_cast<std::size_t>(b)].states;
        const double d = std::hypot(sa(row, state::kNorth) - sb(row, state::kNorth),
                                    sa(row, state::kEast) - sb(row, state::kEast));
        below = d < separation_radius_m(scenario, a, b, t_s) - kSeparationTolerance_m;
      }
    }
    if (below) rows.push_back(static_cast<int>(row));
  }
  return rows;
}

}  // namespace iceplan
