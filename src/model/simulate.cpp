#include "iceplan/simulate.hpp"

#include <algorithm>
#include <cmath>

namespace iceplan {

Trajectory simulate_inputs(const ContinuousModel& model, const Eigen::VectorXd& x0,
                           const Eigen::MatrixXd& inputs, double segment_length_s, int substeps) {
  const int num_segments = static_cast<int>(inputs.rows()) - 1;
  const double h = segment_length_s / substeps;
  Trajectory out;
  out.states.resize(num_segments * substeps + 1, x0.size());
  out.t_s.reserve(static_cast<std::size_t>(num_segments * substeps + 1));
  Eigen::VectorXd x = x0;
  out.states.row(0) = x.transpose();
  out.t_s.push_back(0.0);
  for (int s = 0; s < num_segments; ++s) {
    const Input begin{inputs(s, 0), inputs(s, 1)};
    const Input end{inputs(s + 1, 0), inputs(s + 1, 1)};
    for (int k = 0; k < substeps; ++k) {
      const double w0 = static_cast<double>(k) / substeps,
                   w1 = static_cast<double>(k + 1) / substeps;
      const Input u0{begin.accel_mps2 + w0 * (end.accel_mps2 - begin.accel_mps2),
                     begin.bank_rad + w0 * (end.bank_rad - begin.bank_rad)};
      const Input u1{begin.accel_mps2 + w1 * (end.accel_mps2 - begin.accel_mps2),
                     begin.bank_rad + w1 * (end.bank_rad - begin.bank_rad)};
      const double t = s * segment_length_s + k * h;
      x = rk4_step(model, t, h, x, u0, u1);
      const int row = s * substeps + k + 1;
      out.states.row(row) = x.transpose();
      out.t_s.push_back((s * substeps + k + 1) * h);
    }
  }
  return out;
}

double max_position_deviation(const Trajectory& simulated, const Solution& plan, int substeps) {
  double worst = 0.0;
  for (int j = 0; j < plan.num_nodes(); ++j) {
    const int row = j * substeps;
    if (row >= simulated.states.rows()) break;
    const double dn = simulated.states(row, 0) - plan.states(j, 0);
    const double de = simulated.states(row, 1) - plan.states(j, 1);
    worst = std::max(worst, std::hypot(dn, de));
  }
  return worst;
}

}  // namespace iceplan
