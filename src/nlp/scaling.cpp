#include "nlp/scaling.hpp"

#include <algorithm>
#include <cmath>

namespace iceplan {

QuantitySizes quantity_sizes(const Scenario& scenario) {
  const Horizon& h = scenario.horizon;
  const UavBounds& b = scenario.bounds;
  // (A uniform horizon's product is formed as it always was: its scaling is the same to the bit.)
  double reach = h.refined_node_times_s.empty()
                     ? scenario.start.speed_mps * h.segments * h.segment_length_s
                     : scenario.start.speed_mps * h.duration_s();
  const auto farther = [&](double north_m, double east_m) {
    reach = std::max(reach,
                     std::hypot(north_m - scenario.start.north_m, east_m - scenario.start.east_m));
  };
  for (const Target& target : scenario.targets) farther(target.north_m, target.east_m);
  for (const Zone& zone : scenario.zones) farther(zone.north_m, zone.east_m);

  QuantitySizes sizes;
  sizes.position_m = std::max(1.0, reach);
  sizes.speed_mps = b.speed_max_mps;
  sizes.heading_rad = 1.0;
  for (int t = 0; t < scenario.num_modelled_targets(); ++t) {
    const Target& target = scenario.targets[static_cast<std::size_t>(t)];
    sizes.uncertainty.push_back(std::max(1.0, target.uncertainty.initial));
  }
  sizes.accel_mps2 = std::max(std::abs(b.accel_min_mps2), std::abs(b.accel_max_mps2));
  sizes.bank_rad = std::max(std::abs(b.bank_min_rad), std::abs(b.bank_max_rad));
  return sizes;
}

double objective_scaling(const Eigen::VectorXd& gradient, const Eigen::VectorXd& variable_scaling,
                         const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                         double max_gradient) {
  double largest = 0.0;
  for (Eigen::Index i = 0; i < gradient.size(); ++i) {
    if (lower[i] < upper[i])
      largest = std::max(largest, std::abs(gradient[i] / variable_scaling[i]));
  }
  return largest > max_gradient ? max_gradient / largest : 1.0;
}

}  // namespace iceplan
