#include "nlp/initial_guess.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "iceplan/dynamics.hpp"
#include "iceplan/simulate.hpp"
#include "nlp/generated/uav_defect.hpp"
#include "nlp/generated/uncertainty_defect.hpp"
#include "nlp/kernel_params.hpp"

namespace iceplan {
namespace {

constexpr int kMaxNewtonIterations = 30;
constexpr double kNewtonTolerance = 1e-12;  // on max |defect|, well below the 1e-9 promised

// Writes the n states of node j of z.
void set_node_states(const Layout& layout, int node, const Eigen::VectorXd& x, Eigen::VectorXd& z) {
  for (int i = 0; i < layout.num_states(); ++i) z[layout.state(node, i)] = x[i];
}

// The Hermite-Simpson defect of segment s with zero inputs, as a function of node s+1's
// states, and its Jacobian with respect to them, from the generated kernels.
struct SegmentDefect {
  const Layout& layout;
  const KernelParameters& params;
  int segment;

  // locals: [N0 E0 V0 psi0 a0 phi0 | N1 E1 V1 psi1 a1 phi1 | U0 U1]
  void evaluate(const Eigen::VectorXd& x0, const Eigen::VectorXd& x1, Eigen::VectorXd& d,
                Eigen::MatrixXd& jac) const {
    const int n = layout.num_states();
    double local[Layout::kTargetLocals] = {};
    for (int i = 0; i < Layout::kNumUavStates; ++i) {
      local[i] = x0[i];
      local[6 + i] = x1[i];
    }
    d.resize(n);
    jac.setZero(n, n);
    using generated::UavDefect;
    using generated::UncertaintyDefect;
    double uav_jac[UavDefect::kJacNnz];
    UavDefect::eval(local, params.uav(segment), d.data());
    UavDefect::eval_jac(local, params.uav(segment), uav_jac);
    for (int k = 0; k < UavDefect::kJacNnz; ++k) {
      const int col = UavDefect::kJacCol[k] - 6;  // node s+1 states are locals 6..9
      if (col >= 0 && col < Layout::kNumUavStates) jac(UavDefect::kJacRow[k], col) = uav_jac[k];
    }
    for (int t = 0; t < layout.num_modelled_targets(); ++t) {
      const int row = Layout::kNumUavStates + t;
      local[12] = x0[row];
      local[13] = x1[row];
      double target_jac[UncertaintyDefect::kJacNnz];
      UncertaintyDefect::eval(local, params.target(segment, t), &d[row]);
      UncertaintyDefect::eval_jac(local, params.target(segment, t), target_jac);
      for (int k = 0; k < UncertaintyDefect::kJacNnz; ++k) {
        const int c = UncertaintyDefect::kJacCol[k];
        if (c >= 6 && c < 6 + Layout::kNumUavStates) jac(row, c - 6) = target_jac[k];
        if (c == 13) jac(row, row) = target_jac[k];
      }
    }
  }
};

}  // namespace

Eigen::VectorXd straight_flight_guess(const Scenario& scenario, const Layout& layout) {
  const Eigen::MatrixXd level = Eigen::MatrixXd::Zero(layout.num_nodes(), Layout::kNumInputs);
  const Trajectory flown =
      simulate_inputs(planner_model(scenario), start_state(scenario, layout.num_modelled_targets()),
                      level, scenario.horizon.segment_length_s);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(layout.num_variables());
  for (int j = 0; j < layout.num_nodes(); ++j) {
    set_node_states(layout, j, flown.states.row(j * kSimulationSubsteps).transpose(), z);
  }
  return z;
}

Eigen::VectorXd collocation_guess(const Scenario& scenario, const Layout& layout) {
  const ContinuousModel model = planner_model(scenario);
  const KernelParameters params(scenario, layout);
  const double T = scenario.horizon.segment_length_s;
  const Input level{};
  Eigen::VectorXd z = Eigen::VectorXd::Zero(layout.num_variables());
  Eigen::VectorXd x0 = start_state(scenario, layout.num_modelled_targets());
  set_node_states(layout, 0, x0, z);
  Eigen::VectorXd d;
  Eigen::MatrixXd jac;
  for (int s = 0; s < layout.num_segments(); ++s) {
    // Predict with one RK4 step, then Newton on the segment's defect (thesis eq. 2.41).
    Eigen::VectorXd x1 = rk4_step(model, s * T, T, x0, level, level);
    const SegmentDefect defect{layout, params, s};
    for (int iteration = 0; iteration < kMaxNewtonIterations; ++iteration) {
      defect.evaluate(x0, x1, d, jac);
      if (d.cwiseAbs().maxCoeff() < kNewtonTolerance) break;
      x1 -= jac.partialPivLu().solve(d);
    }
    set_node_states(layout, s + 1, x1, z);
    x0 = x1;
  }
  return z;
}

Eigen::VectorXd initial_guess(const Scenario& scenario, const Layout& layout) {
  switch (scenario.initial_guess) {
    case InitialGuessKind::kStraight:
      return straight_flight_guess(scenario, layout);
    case InitialGuessKind::kCollocation:
      return collocation_guess(scenario, layout);
  }
  return straight_flight_guess(scenario, layout);
}

}  // namespace iceplan
