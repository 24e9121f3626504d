#include "iceplan/dynamics.hpp"

#include <cmath>

namespace iceplan {

double smoothed_distance(double north_m, double east_m, double target_north_m,
                         double target_east_m) {
  const double dn = target_north_m - north_m;
  const double de = target_east_m - east_m;
  return std::sqrt(dn * dn + de * de + kDistanceSmoothing_m * kDistanceSmoothing_m);
}

Eigen::VectorXd rates(const ContinuousModel& model, double t_s, const Eigen::VectorXd& x,
                      const Input& u) {
  Eigen::VectorXd dx(x.size());
  const double north = x[0], east = x[1], speed = x[2], heading = x[3];
  dx[0] = speed * std::cos(heading) + model.wind.north_mps;
  dx[1] = speed * std::sin(heading) + model.wind.east_mps;
  dx[2] = u.accel_mps2;
  dx[3] = kGravity_mps2 * std::tan(u.bank_rad) / speed;
  const double target_time = t_s + model.time_offset_s;
  for (std::size_t t = 0; t < model.targets.size(); ++t) {
    const TargetMotion& target = model.targets[t];
    const UncertaintyModel& c = target.uncertainty;
    const double rho =
        smoothed_distance(north, east, target.north_at(target_time), target.east_at(target_time));
    const double beta = c.b * std::exp(-c.k * rho);
    const Eigen::Index i = state::uncertainty(static_cast<int>(t));
    dx[i] = x[i] * (c.alpha - beta) + c.gamma;
  }
  return dx;
}

Eigen::VectorXd rk4_step(const ContinuousModel& model, double t_s, double h_s,
                         const Eigen::VectorXd& x, const Input& u0, const Input& u1) {
  const Input u_mid{0.5 * (u0.accel_mps2 + u1.accel_mps2), 0.5 * (u0.bank_rad + u1.bank_rad)};
  const Eigen::VectorXd k1 = rates(model, t_s, x, u0);
  const Eigen::VectorXd k2 = rates(model, t_s + 0.5 * h_s, x + 0.5 * h_s * k1, u_mid);
  const Eigen::VectorXd k3 = rates(model, t_s + 0.5 * h_s, x + 0.5 * h_s * k2, u_mid);
  const Eigen::VectorXd k4 = rates(model, t_s + h_s, x + h_s * k3, u1);
  return x + (h_s / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

namespace {

// planner_view: what the planner believes, where a target not yet reported has no observation
// rate (nothing to gain by flying to it); the simulated world has every target as it is.
ContinuousModel model_of(const Scenario& scenario, bool with_drift, bool with_wind,
                         int num_uncertainty, bool planner_view) {
  ContinuousModel model;
  if (with_wind) model.wind = scenario.wind;
  for (int t = 0; t < num_uncertainty; ++t) {
    const Target& target = scenario.targets[t];
    TargetMotion motion;
    motion.north_m = target.north_m;
    motion.east_m = target.east_m;
    if (with_drift) {
      motion.velocity_north_mps = target.drift_north_mps;
      motion.velocity_east_mps = target.drift_east_mps;
    }
    motion.uncertainty = target.uncertainty;
    if (planner_view && !target.reported) motion.uncertainty.b = 0.0;
    model.targets.push_back(motion);
  }
  return model;
}

}  // namespace

std::vector<TargetMotion> planner_targets(const Scenario& scenario) {
  return model_of(scenario, scenario.planner.targets_constant_velocity, false,
                  static_cast<int>(scenario.targets.size()), true)
      .targets;
}

ContinuousModel planner_model(const Scenario& scenario) {
  return model_of(scenario, scenario.planner.targets_constant_velocity, scenario.planner.wind_known,
                  scenario.num_modelled_targets(), true);
}

ContinuousModel true_model(const Scenario& scenario) {
  return model_of(scenario, true, true, static_cast<int>(scenario.targets.size()), false);
}

Eigen::VectorXd start_state(const Scenario& scenario, int num_uncertainty) {
  Eigen::VectorXd x(state::kNumUav + num_uncertainty);
  x[0] = scenario.start.north_m;
  x[1] = scenario.start.east_m;
  x[2] = scenario.start.speed_mps;
  x[3] = scenario.start.heading_rad;
  for (int t = 0; t < num_uncertainty; ++t)
    x[state::uncertainty(t)] = scenario.targets[t].uncertainty.initial;
  return x;
}

}  // namespace iceplan
