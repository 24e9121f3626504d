// The continuous model f(x, u; p) of docs/formulation.md in plain C++: the oracle the generated
// kernels are tested against, and the integrator behind initial guesses, the re-simulation
// of plans and the simulated world of online planning.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "iceplan/scenario.hpp"

namespace iceplan {

// The order of the model's state x = [N, E, V, psi, U_0 .. U_{K-1}] and input u = [a, phi],
// owned here: plan nodes, simulations, flights and the NLP's Layout all index with these.
namespace state {
inline constexpr int kNorth = 0;
inline constexpr int kEast = 1;
inline constexpr int kSpeed = 2;
inline constexpr int kHeading = 3;
inline constexpr int kNumUav = 4;  // the UAV's states; one uncertainty per target follows
constexpr int uncertainty(int target) { return kNumUav + target; }
}  // namespace state
namespace input {
inline constexpr int kAccel = 0;
inline constexpr int kBank = 1;
inline constexpr int kCount = 2;
}  // namespace input

inline constexpr double kGravity_mps2 = 9.81;
// rho = sqrt(dN^2 + dE^2 + eps^2): plain sqrt has an infinite Hessian over the target.
inline constexpr double kDistanceSmoothing_m = 0.01;

// A target as a model sees it: position p0 + v t and its uncertainty constants.
struct TargetMotion {
  double north_m = 0.0;
  double east_m = 0.0;
  double velocity_north_mps = 0.0;
  double velocity_east_mps = 0.0;
  UncertaintyModel uncertainty;

  double north_at(double t_s) const { return north_m + velocity_north_mps * t_s; }
  double east_at(double t_s) const { return east_m + velocity_east_mps * t_s; }
};

// Everything f depends on besides x and u. The state is [N, E, V, psi, U_0 .. U_{K-1}]
// with one U per entry of `targets` (K = targets.size(); empty for the UAV alone).
struct ContinuousModel {
  Wind wind;
  std::vector<TargetMotion> targets;
  double time_offset_s = 0.0;  // model time t corresponds to target time t + offset
};

struct Input {
  double accel_mps2 = 0.0;
  double bank_rad = 0.0;
};

double smoothed_distance(double north_m, double east_m, double target_north_m,
                         double target_east_m);

// dx/dt at model time t.
Eigen::VectorXd rates(const ContinuousModel& model, double t_s, const Eigen::VectorXd& x,
                      const Input& u);

// One classical RK4 step from t over h, the input interpolated linearly from u0 (at t)
// to u1 (at t + h).
Eigen::VectorXd rk4_step(const ContinuousModel& model, double t_s, double h_s,
                         const Eigen::VectorXd& x, const Input& u0, const Input& u1);

// Every target of the scenario as the planner believes it moves: drifting only when
// `planner.targets` is constant_velocity.
std::vector<TargetMotion> planner_targets(const Scenario& scenario);

// The model as the planner of `scenario` sees it (planner: section decides whether target
// drift and wind are in it). Uncertainty states are modelled for scenario.num_modelled_targets().
ContinuousModel planner_model(const Scenario& scenario);

// The simulated world's truth: drifting targets and wind, one uncertainty state per target.
ContinuousModel true_model(const Scenario& scenario);

// The start state [N, E, V, psi, U_0..] with `num_uncertainty` initial uncertainties.
Eigen::VectorXd start_state(const Scenario& scenario, int num_uncertainty);

}  // namespace iceplan
