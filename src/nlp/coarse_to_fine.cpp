#include "nlp/coarse_to_fine.hpp"

#include "iceplan/dynamics.hpp"

namespace iceplan {

Scenario coarse_scenario(const Scenario& fine) {
  Scenario coarse = fine;
  const int S = fine.horizon.segments;
  coarse.horizon.segments = (S + 1) / 2;
  coarse.horizon.segment_length_s =
      S % 2 == 0 ? 2.0 * fine.horizon.segment_length_s
                 : S * fine.horizon.segment_length_s / coarse.horizon.segments;
  return coarse;
}

Eigen::VectorXd interpolate_plan(const Scenario& coarse, const Solution& coarse_plan,
                                 const Scenario& fine, const Layout& fine_layout) {
  const ContinuousModel model = planner_model(coarse);
  const int Sc = coarse.horizon.segments;
  const int S = fine_layout.num_segments();
  const double Tc = coarse.horizon.segment_length_s;
  const auto input_at = [&](int node) {
    return Input{coarse_plan.inputs(node, Layout::kAccel), coarse_plan.inputs(node, Layout::kBank)};
  };
  Eigen::VectorXd z(fine_layout.num_variables());
  for (int j = 0; j <= S; ++j) {
    // Fine node j lies at coarse position j Sc / S = k + tau; the integer part exactly.
    const int k = std::min(j * Sc / S, Sc - 1);
    const double tau = static_cast<double>(j * Sc - k * S) / S;
    const Eigen::VectorXd x0 = coarse_plan.states.row(k).transpose();
    const Eigen::VectorXd x1 = coarse_plan.states.row(k + 1).transpose();
    Eigen::VectorXd x;
    if (tau == 0.0) {
      x = x0;
    } else {
      const Eigen::VectorXd f0 = rates(model, k * Tc, x0, input_at(k));
      const Eigen::VectorXd f1 = rates(model, (k + 1) * Tc, x1, input_at(k + 1));
      const double t2 = tau * tau, t3 = t2 * tau;
      x = (2 * t3 - 3 * t2 + 1) * x0 + (t3 - 2 * t2 + tau) * Tc * f0 + (-2 * t3 + 3 * t2) * x1 +
          (t3 - t2) * Tc * f1;
    }
    const Eigen::RowVectorXd u = tau == 0.0
                                     ? Eigen::RowVectorXd(coarse_plan.inputs.row(k))
                                     : Eigen::RowVectorXd((1 - tau) * coarse_plan.inputs.row(k) +
                                                          tau * coarse_plan.inputs.row(k + 1));
    for (int i = 0; i < fine_layout.num_states(); ++i) z[fine_layout.state(j, i)] = x[i];
    for (int i = 0; i < Layout::kNumInputs; ++i) z[fine_layout.input(j, i)] = u[i];
  }
  // Node 0 is fixed to the fine scenario's start, which the coarse one shares.
  const Eigen::VectorXd x0 = start_state(fine, fine_layout.num_modelled_targets());
  for (int i = 0; i < fine_layout.num_states(); ++i) z[fine_layout.state(0, i)] = x0[i];
  return z;
}

void add_coarse_solve(const Scenario& coarse, const SolveSummary& c, bool fine_started_from_coarse,
                      SolveSummary& fine) {
  CoarseSolve record;
  record.segments = coarse.horizon.segments;
  record.status = c.status;
  record.iterations = c.iterations;
  record.fine_iterations = fine.iterations;
  record.factorizations = c.structured_factorizations + c.mumps_factorizations;
  record.wall_time_s = c.wall_time_s;
  record.fine_started_from_coarse = fine_started_from_coarse;
  fine.coarse_solve = record;
  fine.iterations += c.iterations;
  fine.structured_factorizations += c.structured_factorizations;
  fine.mumps_factorizations += c.mumps_factorizations;
  fine.wall_time_s += c.wall_time_s;
  fine.ipopt_cpu_time_s += c.ipopt_cpu_time_s;
  fine.function_evaluation_cpu_time_s += c.function_evaluation_cpu_time_s;
  fine.evaluation_wall_time_s += c.evaluation_wall_time_s;
  fine.factorization_wall_time_s += c.factorization_wall_time_s;
  fine.linear_solve_wall_time_s += c.linear_solve_wall_time_s;
}

}  // namespace iceplan
