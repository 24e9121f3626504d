#include "nlp/plan_interpolation.hpp"

#include <algorithm>

#include "iceplan/dynamics.hpp"

namespace iceplan {
namespace {

// Where node j of `to` falls on `from`: segment k and the share tau in [0, 1) of the way
// through it. Between two uniform meshes in integers (j Sf / S = k + tau, the integer part
// exactly), so that a node both share is found with tau exactly 0.
struct MeshPosition {
  int segment;
  double tau;
};

MeshPosition position_on(const Mesh& from, const Mesh& to, int j) {
  const int Sf = from.num_segments();
  const int S = to.num_segments();
  if (from.is_uniform() && to.is_uniform()) {
    const int k = std::min(j * Sf / S, Sf - 1);
    return {k, static_cast<double>(j * Sf - k * S) / S};
  }
  const double t = to.time_s(j);
  const int k = from.segment_at(t);
  return {k, std::clamp((t - from.time_s(k)) / from.length_s(k), 0.0, 1.0)};
}

}  // namespace

Eigen::VectorXd interpolate_plan(const Scenario& from, const Solution& plan, const Scenario& to,
                                 const Layout& to_layout) {
  const ContinuousModel model = planner_model(from);
  const Mesh from_mesh = from.horizon.node_mesh();
  const Mesh to_mesh = to.horizon.node_mesh();
  const auto input_at = [&](int node) {
    return Input{plan.inputs(node, Layout::kAccel), plan.inputs(node, Layout::kBank)};
  };
  Eigen::VectorXd z(to_layout.num_variables());
  for (int j = 0; j <= to_layout.num_segments(); ++j) {
    const auto [k, tau] = position_on(from_mesh, to_mesh, j);
    const double T = from_mesh.length_s(k);
    const Eigen::VectorXd x0 = plan.states.row(k).transpose();
    const Eigen::VectorXd x1 = plan.states.row(k + 1).transpose();
    Eigen::VectorXd x;
    if (tau == 0.0) {
      x = x0;
    } else if (tau == 1.0) {
      x = x1;
    } else {
      const Eigen::VectorXd f0 = rates(model, from_mesh.time_s(k), x0, input_at(k));
      const Eigen::VectorXd f1 = rates(model, from_mesh.time_s(k + 1), x1, input_at(k + 1));
      const double t2 = tau * tau, t3 = t2 * tau;
      x = (2 * t3 - 3 * t2 + 1) * x0 + (t3 - 2 * t2 + tau) * T * f0 + (-2 * t3 + 3 * t2) * x1 +
          (t3 - t2) * T * f1;
    }
    const Eigen::RowVectorXd u =
        tau == 0.0 ? Eigen::RowVectorXd(plan.inputs.row(k))
        : tau == 1.0
            ? Eigen::RowVectorXd(plan.inputs.row(k + 1))
            : Eigen::RowVectorXd((1 - tau) * plan.inputs.row(k) + tau * plan.inputs.row(k + 1));
    to_layout.set_node_states(j, x, z);
    for (int i = 0; i < Layout::kNumInputs; ++i) z[to_layout.input(j, i)] = u[i];
  }
  const Eigen::VectorXd x0 = start_state(to, to_layout.num_modelled_targets());
  to_layout.set_node_states(0, x0, z);
  return z;
}

}  // namespace iceplan
