#include "nlp/plan_interpolation.hpp"

#include <algorithm>

#include "iceplan/dynamics.hpp"
#include "iceplan/team.hpp"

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

namespace {

// UAV `uav`'s states and inputs of `plan` (a one-UAV plan: uav 0) at the nodes of `to` in z.
void interpolate_uav(const Scenario& from, const Solution& plan, const Scenario& to,
                     const Layout& to_layout, int uav, Eigen::VectorXd& z) {
  const ContinuousModel model = planner_model(from);
  const Mesh from_mesh = from.horizon.node_mesh();
  const Mesh to_mesh = to.horizon.node_mesh();
  const auto input_at = [&](int node) {
    return Input{plan.inputs(node, Layout::kAccel), plan.inputs(node, Layout::kBank)};
  };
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
    to_layout.set_node_states(j, x, z, uav);
    for (int i = 0; i < Layout::kNumInputs; ++i) z[to_layout.uav_input(j, uav, i)] = u[i];
  }
  const Eigen::VectorXd x0 = start_state(to, to_layout.num_modelled_targets());
  to_layout.set_node_states(0, x0, z, uav);
}

}  // namespace

Eigen::VectorXd interpolate_plan(const Scenario& from, const Solution& plan, const Scenario& to,
                                 const Layout& to_layout) {
  Eigen::VectorXd z(to_layout.num_variables());
  // A team's later UAVs first: the uncertainties kept are the first's (its columns hold the
  // team's U; its own rates interpolate them between nodes, an approximation for a start).
  for (int uav = to_layout.num_uavs() - 1; uav >= 0; --uav) {
    interpolate_uav(uav_scenario(from, uav), uav_solution(plan, uav), uav_scenario(to, uav),
                    to_layout, uav, z);
  }
  return z;
}

}  // namespace iceplan
