// The simulated world of online planning (thesis 4.10): the true model (wind, drifting targets)
// that the UAV flies through by the one rollout (iceplan/simulate.hpp), and the record of the
// flight at every RK4 step. A team's UAVs fly it each by the one rollout of its kinematics, the
// shared uncertainty integrated along all of them as fly_team does (iceplan/team.hpp). The
// planner never reads it; beliefs.hpp says what it is told.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <utility>
#include <vector>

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
  // The UAVs at `scenario`'s starts in the true world, their records sized for `periods`.
  Plant(const Scenario& scenario, const ReplanPeriods& periods);

  const ContinuousModel& truth() const { return truth_; }
  int num_uavs() const { return static_cast<int>(x_.size()); }
  // UAV `uav`'s N, E, V, psi, then the uncertainty of every target in the true model (the
  // team's, the same for every UAV).
  const Eigen::VectorXd& state(int uav = 0) const { return x_[static_cast<std::size_t>(uav)]; }

  // Flies each UAV's `inputs` (node 0 at flight time t_s, first-order hold) for duration_s: each
  // record gains a row per RK4 step and, for the flight's last period, one at its end.
  void fly(const std::vector<Eigen::MatrixXd>& inputs, double t_s, double duration_s,
           bool last_period);
  // `inputs` flown from the current states at flight time t_s for duration_s, recorded to the
  // end, without moving the plant: a path per UAV.
  std::vector<Trajectory> fly_open_loop(const std::vector<Eigen::MatrixXd>& inputs, double t_s,
                                        double duration_s) const;

  // The records, one per UAV, handed over once the flight is over.
  std::vector<Trajectory> take_flown() { return std::move(flown_); }

 private:
  // Flies inputs from x, writing a row per step start into each UAV's path from `row` on and,
  // with `end`, one at the end. Returns the next free row.
  int fly_into(const std::vector<Eigen::MatrixXd>& inputs, double t_s, double duration_s, bool end,
               std::vector<Eigen::VectorXd>& x, std::vector<Trajectory>& paths, int row) const;
  int fly_team_into(const std::vector<Eigen::MatrixXd>& inputs, double t_s, double duration_s,
                    bool end, std::vector<Eigen::VectorXd>& x, std::vector<Trajectory>& paths,
                    int row) const;
  // Row `row` of `path`: the time, the state, the input applied from then on, every target's
  // true position.
  void record(Trajectory& path, int row, double t_s, const Eigen::VectorXd& x,
              const Input& u) const;
  std::vector<Trajectory> sized_paths(int rows) const;

  ContinuousModel truth_;
  ContinuousModel kinematics_;  // the truth without its targets: a team's UAVs are flown in it
  double segment_length_s_;
  std::vector<Eigen::VectorXd> x_;
  std::vector<Trajectory> flown_;
  int next_row_ = 0;
};

}  // namespace iceplan
