#include "mpc/plant.hpp"

#include <cmath>

#include "iceplan/simulate.hpp"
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
      segment_length_s_(scenario.horizon.segment_length_s),
      x_(start_state(scenario, static_cast<int>(scenario.targets.size()))) {
  int rows = 1;
  for (int k = 0; k < periods.count; ++k) {
    rows += FirstOrderHoldFlight::num_steps(periods.length_s(k), segment_length_s_);
  }
  flown_ = sized_path(rows);
}

Trajectory Plant::sized_path(int rows) const {
  const auto num_targets = static_cast<int>(truth_.targets.size());
  Trajectory path;
  path.t_s.assign(static_cast<std::size_t>(rows), 0.0);
  path.states.setZero(rows, state::kNumUav + num_targets);
  path.inputs.setZero(rows, input::kCount);
  path.targets.setZero(rows, 2 * num_targets);
  return path;
}

void Plant::fly(const Eigen::MatrixXd& inputs, double t_s, double duration_s, bool last_period) {
  next_row_ = fly_into(inputs, t_s, duration_s, last_period, x_, flown_, next_row_);
}

Trajectory Plant::fly_open_loop(const Eigen::MatrixXd& inputs, double t_s,
                                double duration_s) const {
  Trajectory path = sized_path(FirstOrderHoldFlight::num_steps(duration_s, segment_length_s_) + 1);
  Eigen::VectorXd x = x_;
  fly_into(inputs, t_s, duration_s, true, x, path, 0);
  return path;
}

int Plant::fly_into(const Eigen::MatrixXd& inputs, double t_s, double duration_s, bool end,
                    Eigen::VectorXd& x, Trajectory& path, int row) const {
  // Row r: the time, the state, the input applied from then on, every target's true position.
  const auto record = [&](double time_s, const Input& u) {
    path.t_s[static_cast<std::size_t>(row)] = time_s;
    path.states.row(row) = x.transpose();
    path.inputs(row, input::kAccel) = u.accel_mps2;
    path.inputs(row, input::kBank) = u.bank_rad;
    for (std::size_t k = 0; k < truth_.targets.size(); ++k) {
      const auto c = static_cast<Eigen::Index>(2 * k);
      path.targets(row, c) = truth_.targets[k].north_at(time_s);
      path.targets(row, c + 1) = truth_.targets[k].east_at(time_s);
    }
    ++row;
  };
  const FirstOrderHoldFlight flight(truth_, inputs, segment_length_s_, duration_s, t_s);
  const int steps = flight.num_steps();
  for (int i = 0; i < steps; ++i) {
    record(flight.time_s(i), flight.input(i));
    x = flight.step(i, x);
  }
  if (end) record(flight.time_s(steps), flight.input(steps));
  return row;
}

}  // namespace iceplan
