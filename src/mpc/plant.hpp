// The simulated world of online planning (thesis 4.10): the true model (wind, drifting targets)
// that the UAV flies through by the one rollout (iceplan/simulate.hpp), and the record of the
// flight at every RK4 step. The planner never reads it; beliefs.hpp says what it is told.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <utility>

#include "iceplan/dynamics.hpp"
#include "iceplan/scenario.hpp"
#include "iceplan/simulate.hpp"

namespace iceplan {

// Flight times are sums of multiples of T/10: equal within this.
inline constexpr double kFlightTimeTolerance_s = 1e-9;

// When the planner re-plans: every mpc.replan_every_s, rounded to whole segments, from t = 0
// until mpc.duration_s, the last period cut short.
struct ReplanPeriods {
  explicit ReplanPeriods(const Scenario& scenario);
  int count = 0;
  double period_s = 0.0;
  double duration_s = 0.0;

  double start_s(int k) const { return k * period_s; }
  double length_s(int k) const { return std::min(period_s, duration_s - start_s(k)); }
};

class Plant {
 public:
  // The UAV at `scenario`'s start in the true world, its record sized for `periods`.
  Plant(const Scenario& scenario, const ReplanPeriods& periods);

  const ContinuousModel& truth() const { return truth_; }
  // N, E, V, psi, then the uncertainty of every target in the true model.
  const Eigen::VectorXd& state() const { return x_; }

  // Flies `inputs` (node 0 at flight time t_s, first-order hold) for duration_s: the record
  // gains a row per RK4 step and, for the flight's last period, one at its end.
  void fly(const Eigen::MatrixXd& inputs, double t_s, double duration_s, bool last_period);
  // `inputs` flown from the current state at flight time t_s for duration_s, recorded to the
  // end, without moving the plant.
  Trajectory fly_open_loop(const Eigen::MatrixXd& inputs, double t_s, double duration_s) const;

  // The record, handed over once the flight is over.
  Trajectory take_flown() { return std::move(flown_); }

 private:
  // Flies inputs from x, writing a row per step start into `path` from `row` on and, with
  // `end`, one at the end. Returns the next free row.
  int fly_into(const Eigen::MatrixXd& inputs, double t_s, double duration_s, bool end,
               Eigen::VectorXd& x, Trajectory& path, int row) const;
  Trajectory sized_path(int rows) const;

  ContinuousModel truth_;
  double segment_length_s_;
  Eigen::VectorXd x_;
  Trajectory flown_;
  int next_row_ = 0;
};

}  // namespace iceplan
