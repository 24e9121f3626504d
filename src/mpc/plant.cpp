#include "mpc/plant.hpp"

#include <cmath>

#include "iceplan/simulate.hpp"
#include "iceplan/team.hpp"
#include "scenario/validate.hpp"

namespace iceplan {

ReplanPeriods::ReplanPeriods(const Scenario& scenario) : duration_s(scenario.mpc->duration_s) {
  // The schedule validate() measures mpc.inject_failures_at_steps against.
  const ReplanSchedule schedule = replan_schedule(scenario.horizon, *scenario.mpc);
  count = schedule.count;
  period_s = schedule.period_s;
}

Plant::Plant(const Scenario& scenario, const ReplanPeriods& periods)
    : truth_(true_model(scenario)),
      kinematics_(kinematics_of(truth_)),
      segment_length_s_(scenario.horizon.segment_length_s) {
  const auto num_targets = static_cast<int>(scenario.targets.size());
  for (int uav = 0; uav < scenario.num_uavs(); ++uav) {
    x_.push_back(start_state(uav_scenario(scenario, uav), num_targets));
  }
  int rows = 1;
  for (int k = 0; k < periods.count; ++k) {
    rows += FirstOrderHoldFlight::num_steps(periods.length_s(k), segment_length_s_);
  }
  flown_ = sized_paths(rows);
}

std::vector<Trajectory> Plant::sized_paths(int rows) const {
  const auto num_targets = static_cast<int>(truth_.targets.size());
  Trajectory path;
  path.t_s.assign(static_cast<std::size_t>(rows), 0.0);
  path.states.setZero(rows, state::kNumUav + num_targets);
  path.inputs.setZero(rows, input::kCount);
  path.targets.setZero(rows, 2 * num_targets);
  return std::vector<Trajectory>(x_.size(), path);
}

void Plant::fly(const std::vector<Eigen::MatrixXd>& inputs, double t_s, double duration_s,
                bool last_period) {
  next_row_ = fly_into(inputs, t_s, duration_s, last_period, x_, flown_, next_row_);
}

std::vector<Trajectory> Plant::fly_open_loop(const std::vector<Eigen::MatrixXd>& inputs, double t_s,
                                             double duration_s) const {
  std::vector<Trajectory> paths =
      sized_paths(FirstOrderHoldFlight::num_steps(duration_s, segment_length_s_) + 1);
  std::vector<Eigen::VectorXd> x = x_;
  fly_into(inputs, t_s, duration_s, true, x, paths, 0);
  return paths;
}

void Plant::record(Trajectory& path, int row, double t_s, const Eigen::VectorXd& x,
                   const Input& u) const {
  path.t_s[static_cast<std::size_t>(row)] = t_s;
  path.states.row(row) = x.transpose();
  path.inputs(row, input::kAccel) = u.accel_mps2;
  path.inputs(row, input::kBank) = u.bank_rad;
  for (std::size_t k = 0; k < truth_.targets.size(); ++k) {
    const auto c = static_cast<Eigen::Index>(2 * k);
    path.targets(row, c) = truth_.targets[k].north_at(t_s);
    path.targets(row, c + 1) = truth_.targets[k].east_at(t_s);
  }
}

int Plant::fly_into(const std::vector<Eigen::MatrixXd>& inputs, double t_s, double duration_s,
                    bool end, std::vector<Eigen::VectorXd>& x, std::vector<Trajectory>& paths,
                    int row) const {
  if (x.size() > 1) return fly_team_into(inputs, t_s, duration_s, end, x, paths, row);
  const FirstOrderHoldFlight flight(truth_, inputs.front(), segment_length_s_, duration_s, t_s);
  const int steps = flight.num_steps();
  for (int i = 0; i < steps; ++i) {
    record(paths.front(), row++, flight.time_s(i), x.front(), flight.input(i));
    x.front() = flight.step(i, x.front());
  }
  if (end) record(paths.front(), row++, flight.time_s(steps), x.front(), flight.input(steps));
  return row;
}

int Plant::fly_team_into(const std::vector<Eigen::MatrixXd>& inputs, double t_s, double duration_s,
                         bool end, std::vector<Eigen::VectorXd>& x, std::vector<Trajectory>& paths,
                         int row) const {
  // Each UAV's kinematics over the period, at every step boundary; then the team's U along all.
  std::vector<FirstOrderHoldFlight> flights;
  flights.reserve(x.size());
  std::vector<Trajectory> kinematic(x.size());
  for (std::size_t uav = 0; uav < x.size(); ++uav) {
    flights.emplace_back(kinematics_, inputs[uav], segment_length_s_, duration_s, t_s);
    const int steps = flights.back().num_steps();
    Trajectory& path = kinematic[uav];
    path.states.resize(steps + 1, state::kNumUav);
    Eigen::VectorXd kin = x[uav].head(state::kNumUav);
    for (int i = 0; i <= steps; ++i) {
      path.t_s.push_back(flights.back().time_s(i));
      path.states.row(i) = kin.transpose();
      if (i < steps) kin = flights.back().step(i, kin);
    }
  }
  const auto K = static_cast<Eigen::Index>(truth_.targets.size());
  const Eigen::MatrixXd team_u = team_uncertainty_along(truth_, kinematic, x.front().tail(K));
  const int steps = flights.front().num_steps();
  const int last = end ? steps : steps - 1;
  for (std::size_t uav = 0; uav < x.size(); ++uav) {
    Eigen::VectorXd state(state::kNumUav + K);
    for (int i = 0; i <= steps; ++i) {
      state << kinematic[uav].states.row(i).transpose(), team_u.row(i).transpose();
      if (i <= last) {
        record(paths[uav], row + i, kinematic[uav].t_s[static_cast<std::size_t>(i)], state,
               flights[uav].input(i));
      }
    }
    x[uav] = state;
  }
  return row + last + 1;
}

}  // namespace iceplan
