// Several UAVs on one field (`uavs:`, Scenario::team): the NLP plans them together on the shared
// uncertainty; everything that concerns one UAV alone (its route start, its checks, its files and
// missions) sees it through the one-UAV views made here, so the single-UAV code serves each.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "iceplan/dynamics.hpp"
#include "iceplan/report.hpp"
#include "iceplan/scenario.hpp"
#include "iceplan/simulate.hpp"
#include "iceplan/solution.hpp"

namespace iceplan {

// The scenario as UAV `uav` of its team alone sees it: its start and bounds, no team and no
// separation; its output directory <output_dir>/<name>. A one-UAV scenario is its own view.
Scenario uav_scenario(const Scenario& scenario, int uav);

// UAV `uav`'s part of a team plan as a one-UAV Solution (its states with the team's U, its inputs
// and route; the team's mesh, multipliers and summary). A one-UAV plan is its own view.
Solution uav_solution(const Solution& plan, int uav);

// The team's flight: each UAV's inputs flown by the one rollout (FirstOrderHoldFlight, the UAV's
// kinematics alone: they do not couple), and every target's uncertainty integrated by RK4 along
// all of them with the observation rates summed; each UAV's position at a step's midpoint is the
// cubic Hermite interpolant of its step's ends. Per UAV: rows at every RK4 step boundary, columns
// as the model's state (N, E, V, psi, then the team's U_0 .. U_{K-1}).
std::vector<Trajectory> fly_team(const Scenario& scenario,
                                 const std::vector<Eigen::MatrixXd>& inputs, const Mesh& mesh,
                                 int substeps = kSimulationSubsteps);
// The same in `model` (its wind and targets): the planner's, or the scoring one of a report.
std::vector<Trajectory> fly_team(const Scenario& scenario, const ContinuousModel& model,
                                 const std::vector<Eigen::MatrixXd>& inputs, const Mesh& mesh,
                                 int substeps = kSimulationSubsteps);
// The same from any state at any time: UAV u from starts[u] (its N, E, V, psi), the team's U from
// `uncertainty` (one per target of `model`), node 0 at flight time start_time_s (a hot start's
// rollout and tail, the online planner's checks).
std::vector<Trajectory> fly_team_from(const ContinuousModel& model,
                                      const std::vector<Eigen::VectorXd>& starts,
                                      const Eigen::VectorXd& uncertainty,
                                      const std::vector<Eigen::MatrixXd>& inputs, const Mesh& mesh,
                                      int substeps = kSimulationSubsteps,
                                      double start_time_s = 0.0);
// The team's U along given kinematic flights (rows at the same times t_s, columns N, E, V, psi
// first), from `initial` at row 0, as fly_team integrates it: one row per flight row, one column
// per target of `model`. The online planner's plant flies its UAVs with it.
Eigen::MatrixXd team_uncertainty_along(const ContinuousModel& model,
                                       const std::vector<Trajectory>& flights,
                                       const Eigen::VectorXd& initial);
// `model` without its targets: what a UAV's kinematics alone are flown in.
ContinuousModel kinematics_of(const ContinuousModel& model);

// The least distance UAVs a and b of scenario.team are to keep at plan time t (the yardstick's):
// separation_m, or for two that start closer (a shared launch point) their start distance grown
// by half of what two part by when one turns away at the bank bound from the slower start speed
// and the other flies straight on (R (1 - cos wt) for wt <= pi, then V more each second), up to
// separation_m. Three from one point can all part that fast: left, straight and right.
double separation_radius_m(const Scenario& scenario, int a, int b, double t_s);

// The separation rows hold the plan this much further apart: each UAV's flight may leave its
// plan by horizon.max_deviation_m, so a pair's distance by twice that.
inline constexpr double kSeparationMarginDeviations = 2.0;
// What the rows hold: separation_radius_m plus that margin, but never more than three quarters
// of what the two can have parted since the start (so that a shared launch stays feasible).
double planned_separation_radius_m(const Scenario& scenario, int a, int b, double t_s);

// A flight keeps the separation when no pair comes closer than separation_radius_m less this (a
// cm, as a zone's kZoneViolationTolerance_m: the rows hold at the nodes and collocation points).
inline constexpr double kSeparationTolerance_m = 0.01;

// The rows of a team's flights (sampled at the same times, scenario's flight time; from the second
// row on) at which some pair comes closer than separation_radius_m less kSeparationTolerance_m:
// the yardstick's separation test, and where the mesh refinement splits.
std::vector<int> rows_below_separation(const Scenario& scenario,
                                       const std::vector<Trajectory>& flights);

// The team's yardstick for one target: which UAVs' flights observed it (within 1/k) and passed
// over it, and when each came closest; its uncertainty is the team's.
struct TeamTargetReport {
  std::string name;
  std::vector<int> observed_by;  // UAV indices, in team order
  std::vector<int> overflown_by;
  std::vector<double> flown_min_distance_m;  // per UAV, along its flight
  double uncertainty_integral = 0.0;         // int U dt along the team's flight
  double uncertainty_final = 0.0;
};

struct TeamReport {
  // Each UAV's own yardstick (evaluate_plan of its view), its uncertainty the team's.
  std::vector<PlanReport> uavs;
  std::vector<TeamTargetReport> targets;
  // Counted once per target whatever the number of UAVs that saw it; the information (int U dt)
  // has every UAV's observation in it.
  int observed = 0;
  int overflown = 0;
  double uncertainty_integral = 0.0;
  std::optional<double> route_start_uncertainty_integral;  // the team's route start, flown
  // Along the RK4 flights (at every step boundary), over every pair: the least distance, when,
  // and whether it fell below separation_radius_m by more than kSeparationTolerance_m.
  double min_separation_m = 0.0;
  double min_separation_t_s = 0.0;
  bool separation_violated = false;
  double rk4_max_position_deviation_m = 0.0;  // the worst UAV's
};

// The team's part of the yardstick along every UAV's sampled flight (rows at the same times,
// columns as fly_team's: the U columns are the team's): per target who observed and who overflew
// it and how close each came (with `targets`' true motion), the counts, the team's int U dt, and
// the separation along the flights (from the second row on, against separation_radius_m of
// `scenario`, whose flight time the rows' t_s are). Leaves uavs, route_start_uncertainty_integral
// and rk4_max_position_deviation_m to the caller.
TeamReport score_team_flights(const Scenario& scenario, const std::vector<Trajectory>& flights,
                              const std::vector<TargetMotion>& targets,
                              double overflight_radius_m = kDefaultOverflightRadius_m);

// The yardstick of a team plan (solution.team non-empty): every UAV's report and the team's.
TeamReport evaluate_team_plan(const Scenario& scenario, const Solution& solution,
                              double overflight_radius_m = kDefaultOverflightRadius_m);

}  // namespace iceplan
