// The collocation NLP as an Ipopt::TNLP. Structure (layout, sparsity, parameters) is built
// once; each callback delegates to one value pass over for_each_block in a few lines.
#pragma once

#include <Eigen/Core>
#include <IpTNLP.hpp>
#include <optional>
#include <vector>

#include "iceplan/scenario.hpp"
#include "kkt/stage_map.hpp"
#include "nlp/kernel_params.hpp"
#include "nlp/layout.hpp"
#include "nlp/sparsity.hpp"

namespace iceplan {

class CollocationNlp : public Ipopt::TNLP {
 public:
  explicit CollocationNlp(const Scenario& scenario);

  // New start state, target positions, weights, bounds: same shape as at construction.
  void update(const Scenario& scenario);
  // The point Ipopt starts from; multipliers are used only with warm_start_init_point.
  void set_starting_point(const Eigen::VectorXd& z, const Eigen::VectorXd& constraint_mult = {},
                          const Eigen::VectorXd& lower_mult = {},
                          const Eigen::VectorXd& upper_mult = {});

  const Layout& layout() const { return layout_; }
  const Sparsity& sparsity() const { return sparsity_; }
  const Eigen::VectorXd& lower_bounds() const { return z_lower_; }
  const Eigen::VectorXd& upper_bounds() const { return z_upper_; }
  // The bounds on z that this NLP sets for `scenario` (what update(scenario) would give): speed,
  // acceleration and bank at every node, node 0's states fixed to the start state (lower =
  // upper), +-2e19 (none, to Ipopt) elsewhere. The one place bounds are made; the hot start asks.
  // With recovery.heading_rad the recovery node's heading lies within the tolerance of the
  // approach heading on the branch (2 pi n away) nearest `reference`'s heading there (a point
  // of this layout), or nearest the start heading without one; set_starting_point re-centres
  // it on the starting point, so that the plan keeps its start's number of turns.
  void variable_bounds(const Scenario& scenario, Eigen::VectorXd& lower, Eigen::VectorXd& upper,
                       const Eigen::VectorXd* reference = nullptr) const;
  // The bounds on g: 0 for every defect; for a path row [1, inf) outside a keep-out circle,
  // (-inf, 1] inside a keep-in or the recovery circle (the rows are (rho / r)^2).
  void constraint_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const;
  // max over the rows of g of how far g lies outside its bounds (0 when feasible).
  double max_constraint_violation(const Eigen::VectorXd& g) const;
  // The stage of every variable and constraint, with what Ipopt keeps of them (src/kkt/).
  kkt::StageMap stage_map() const;

  // The NLP's functions, usable without Ipopt (tests, verification). Each returns false
  // when a value is not finite.
  bool objective(const double* z, double& value) const;
  bool objective_gradient(const double* z, double* gradient) const;
  bool constraints(const double* z, double* g) const;
  bool jacobian_values(const double* z, double* values) const;
  bool hessian_values(const double* z, double objective_factor, const double* lambda,
                      double* values) const;

  // What finalize_solution received.
  struct Result {
    Ipopt::SolverReturn status = Ipopt::UNASSIGNED;
    Eigen::VectorXd z, constraint_multipliers, lower_bound_multipliers, upper_bound_multipliers;
    Eigen::VectorXd g;
    double objective_value = 0.0;
  };
  const Result& result() const { return result_; }
  double evaluation_wall_time_s() const { return evaluation_wall_time_s_; }
  void reset_evaluation_timer() { evaluation_wall_time_s_ = 0.0; }

  // Ipopt::TNLP
  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  // Called by Ipopt only with nlp_scaling_method=user-scaling (`solver.scaling: layout`): the
  // Layout's scaling of the scenario's quantity sizes; the objective's factor at the start.
  bool get_scaling_parameters(Ipopt::Number& obj_scaling, bool& use_x_scaling, Ipopt::Index n,
                              Ipopt::Number* x_scaling, bool& use_g_scaling, Ipopt::Index m,
                              Ipopt::Number* g_scaling) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda,
                          Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
              Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                   Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
              Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
                  Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                  Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor,
              Ipopt::Index m, const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess,
              Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;

 private:
  std::vector<ZoneKind> zone_kinds_;
  Layout layout_;
  KernelParameters params_;
  Sparsity sparsity_;
  QuantitySizes sizes_;
  struct ApproachHeading {
    int variable = 0;  // the recovery node's heading in z
    double heading_rad = 0.0;
    double tolerance_rad = 0.0;
  };
  // One per UAV (every UAV of a team lines up with the approach), none without a heading.
  static std::vector<ApproachHeading> approach_headings(const Scenario& scenario,
                                                        const Layout& layout);
  std::vector<ApproachHeading> approaches_;
  Eigen::VectorXd z_lower_, z_upper_;
  Eigen::VectorXd g_lower_, g_upper_;
  Eigen::VectorXd start_z_, start_constraint_mult_, start_lower_mult_, start_upper_mult_;
  mutable std::vector<double> hessian_scratch_;
  double evaluation_wall_time_s_ = 0.0;
  Result result_;
};

}  // namespace iceplan
