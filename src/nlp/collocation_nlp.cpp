#include "nlp/collocation_nlp.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "iceplan/dynamics.hpp"
#include "iceplan/team.hpp"
#include "nlp/blocks.hpp"
#include "nlp/scaling.hpp"
#include "nlp/target_windows.hpp"
#include "route/uncertainty_growth.hpp"

namespace iceplan {
namespace {

constexpr double kInfinity = 2e19;  // Ipopt's default nlp_upper_bound_inf is 1e19

bool all_finite(const double* values, int count) {
  for (int i = 0; i < count; ++i) {
    if (!std::isfinite(values[i])) return false;
  }
  return true;
}

// Adds the wall time of its scope to a counter: the callbacks' own share of a solve.
class ScopedTimer {
 public:
  explicit ScopedTimer(double& total_s) : total_s_(total_s), start_(Clock::now()) {}
  ~ScopedTimer() { total_s_ += std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  using Clock = std::chrono::steady_clock;
  double& total_s_;
  Clock::time_point start_;
};

// Hessian nonzeros of the kernel with the most: one scratch buffer serves every block.
template <class... K>
constexpr int largest_hessian(generated::KernelList<K...>) {
  return std::max({K::kHessNnz...});
}

struct ObjectiveValue {
  const double* z;
  double value = 0.0;
  template <Kernel K>
  void constraint(const Locals<K>&, const double*, int) {}
  template <Kernel K>
  void objective(const Locals<K>& locals, const double* p) {
    const auto local = gather<K>(locals, z);
    double out[1];
    K::eval(local.data(), p, out);
    value += out[0];
  }
};

struct ObjectiveGradient {
  const double* z;
  double* gradient;
  template <Kernel K>
  void constraint(const Locals<K>&, const double*, int) {}
  template <Kernel K>
  void objective(const Locals<K>& locals, const double* p) {
    const auto local = gather<K>(locals, z);
    std::array<double, K::kJacNnz> jac;
    K::eval_jac(local.data(), p, jac.data());
    for (int k = 0; k < K::kJacNnz; ++k) gradient[locals[K::kJacCol[k]]] += jac[k];
  }
};

struct ConstraintValues {
  const double* z;
  double* g;
  template <Kernel K>
  void constraint(const Locals<K>& locals, const double* p, int first_row) {
    const auto local = gather<K>(locals, z);
    K::eval(local.data(), p, g + first_row);
  }
  template <Kernel K>
  void objective(const Locals<K>&, const double*) {}
};

struct JacobianValues {
  const double* z;
  double* values;  // advanced block by block, in traversal order
  template <Kernel K>
  void constraint(const Locals<K>& locals, const double* p, int) {
    const auto local = gather<K>(locals, z);
    K::eval_jac(local.data(), p, values);
    values += K::kJacNnz;
  }
  template <Kernel K>
  void objective(const Locals<K>&, const double*) {}
};

struct HessianValues {
  const double* z;
  double objective_factor;
  const double* lambda;
  double* values;
  const int* destination;  // advanced entry by entry, in traversal order
  double* scratch;

  template <Kernel K>
  void constraint(const Locals<K>& locals, const double* p, int first_row) {
    add<K>(locals, p, lambda + first_row);
  }
  template <Kernel K>
  void objective(const Locals<K>& locals, const double* p) {
    add<K>(locals, p, &objective_factor);
  }
  template <Kernel K>
  void add(const Locals<K>& locals, const double* p, const double* multipliers) {
    if constexpr (K::kHessNnz > 0) {
      const auto local = gather<K>(locals, z);
      K::eval_hess(local.data(), p, multipliers, scratch);
      for (int k = 0; k < K::kHessNnz; ++k) values[destination[k]] += scratch[k];
      destination += K::kHessNnz;
    }
  }
};

// The node of each required visit: the one nearest its time, 1 at the earliest.
std::vector<int> visit_nodes(const Scenario& scenario) {
  const Mesh mesh = scenario.horizon.node_mesh();
  std::vector<int> nodes;
  for (const RequiredVisit& visit : scenario.required_visits) {
    nodes.push_back(std::max(1, mesh.nearest_node(visit.time_s)));
  }
  return nodes;
}

std::vector<int> visit_uavs(const Scenario& scenario) {
  std::vector<int> uavs;
  for (const RequiredVisit& visit : scenario.required_visits) uavs.push_back(visit.uav);
  return uavs;
}

std::vector<ZoneKind> zone_kinds(const Scenario& scenario) {
  std::vector<ZoneKind> kinds;
  for (const Zone& zone : scenario.zones) kinds.push_back(zone.kind);
  return kinds;
}

}  // namespace

std::vector<CollocationNlp::ApproachHeading> CollocationNlp::approach_headings(
    const Scenario& scenario, const Layout& layout) {
  if (!scenario.recovery || !scenario.recovery->heading_rad || !layout.has_recovery()) return {};
  std::vector<ApproachHeading> approaches;
  for (int uav = 0; uav < layout.num_uavs(); ++uav) {
    approaches.push_back({layout.uav_state(recovery_node(scenario), uav, Layout::kHeading),
                          *scenario.recovery->heading_rad,
                          scenario.recovery->heading_tolerance_rad});
  }
  return approaches;
}

CollocationNlp::CollocationNlp(const Scenario& scenario)
    : zone_kinds_(zone_kinds(scenario)),
      layout_(scenario.horizon.segments, scenario.num_modelled_targets(),
              static_cast<int>(scenario.zones.size()), scenario.recovery.has_value(),
              node_windows(scenario), visit_nodes(scenario), scenario.num_uavs(),
              scenario.separation_m > 0.0, visit_uavs(scenario)),
      params_(scenario, layout_),
      sparsity_(build_sparsity(layout_, params_)),
      sizes_(quantity_sizes(scenario)),
      z_lower_(layout_.num_variables()),
      z_upper_(layout_.num_variables()),
      hessian_scratch_(static_cast<std::size_t>(largest_hessian(generated::AllKernels{}))) {
  approaches_ = approach_headings(scenario, layout_);
  variable_bounds(scenario, z_lower_, z_upper_);
  constraint_bounds(g_lower_, g_upper_);
}

void CollocationNlp::update(const Scenario& scenario) {
  const auto same_kind = [](const Zone& zone, ZoneKind kind) { return zone.kind == kind; };
  if (!std::equal(scenario.zones.begin(), scenario.zones.end(), zone_kinds_.begin(),
                  zone_kinds_.end(), same_kind) ||
      scenario.recovery.has_value() != layout_.has_recovery() ||
      static_cast<int>(scenario.required_visits.size()) != layout_.num_visits() ||
      scenario.num_uavs() != layout_.num_uavs()) {
    throw std::invalid_argument(
        "CollocationNlp::update: the zones, the recovery, the visits or the team changed");
  }
  params_.assign(scenario);
  sizes_ = quantity_sizes(scenario);
  approaches_ = approach_headings(scenario, layout_);
  variable_bounds(scenario, z_lower_, z_upper_);
}

void CollocationNlp::constraint_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  lower.setZero(layout_.num_constraints());
  upper.setZero(layout_.num_constraints());
  for (int z = 0; z < layout_.num_zones(); ++z) {
    const bool keep_out = zone_kinds_[static_cast<std::size_t>(z)] == ZoneKind::kKeepOut;
    auto bound = [&](int row) {
      lower[row] = keep_out ? 1.0 : -kInfinity;
      upper[row] = keep_out ? kInfinity : 1.0;
    };
    for (int uav = 0; uav < layout_.num_uavs(); ++uav) {
      for (int j = 1; j < layout_.num_nodes(); ++j) bound(layout_.zone_node_row(j, z, uav));
      for (int s = 0; s < layout_.num_segments(); ++s) bound(layout_.zone_midpoint_row(s, z, uav));
    }
  }
  if (layout_.has_recovery()) {
    for (int uav = 0; uav < layout_.num_uavs(); ++uav) {
      for (int j = 1; j < layout_.num_nodes(); ++j) {
        lower[layout_.recovery_row(j, uav)] = -kInfinity;
        upper[layout_.recovery_row(j, uav)] = 1.0;
      }
    }
  }
  for (int p = 0; p < layout_.num_uav_pairs(); ++p) {
    for (int j = 1; j < layout_.num_nodes(); ++j) {
      lower[layout_.separation_node_row(j, p)] = 1.0;
      upper[layout_.separation_node_row(j, p)] = kInfinity;
    }
    for (int s = 0; s < layout_.num_segments(); ++s) {
      lower[layout_.separation_midpoint_row(s, p)] = 1.0;
      upper[layout_.separation_midpoint_row(s, p)] = kInfinity;
    }
  }
  for (int v = 0; v < layout_.num_visits(); ++v) {
    lower[layout_.visit_row(v)] = -kInfinity;
    upper[layout_.visit_row(v)] = 1.0;
  }
}

namespace {

template <class Approach>
void bound_heading_near(const Approach& approach, double reference_rad, Eigen::VectorXd& lower,
                        Eigen::VectorXd& upper) {
  const double turns = std::round((reference_rad - approach.heading_rad) / (2.0 * M_PI));
  const double centre = approach.heading_rad + 2.0 * M_PI * turns;
  lower[approach.variable] = centre - approach.tolerance_rad;
  upper[approach.variable] = centre + approach.tolerance_rad;
}

}  // namespace

void CollocationNlp::variable_bounds(const Scenario& scenario, Eigen::VectorXd& lower,
                                     Eigen::VectorXd& upper,
                                     const Eigen::VectorXd* reference) const {
  lower.setConstant(layout_.num_variables(), -kInfinity);
  upper.setConstant(layout_.num_variables(), kInfinity);
  for (int uav = 0; uav < layout_.num_uavs(); ++uav) {
    const UavBounds& b = scenario.team.empty()
                             ? scenario.bounds
                             : scenario.team[static_cast<std::size_t>(uav)].bounds;
    for (int j = 0; j < layout_.num_nodes(); ++j) {
      lower[layout_.uav_state(j, uav, Layout::kSpeed)] = b.speed_min_mps;
      upper[layout_.uav_state(j, uav, Layout::kSpeed)] = b.speed_max_mps;
      lower[layout_.uav_input(j, uav, Layout::kAccel)] = b.accel_min_mps2;
      upper[layout_.uav_input(j, uav, Layout::kAccel)] = b.accel_max_mps2;
      lower[layout_.uav_input(j, uav, Layout::kBank)] = b.bank_min_rad;
      upper[layout_.uav_input(j, uav, Layout::kBank)] = b.bank_max_rad;
    }
  }
  if (scenario.solver.uncertainty_nonnegative) {
    for (int j = 0; j < layout_.num_nodes(); ++j) {
      for (int t = 0; t < layout_.num_modelled_targets(); ++t) {
        if (layout_.uncertainty(j, t) >= 0) lower[layout_.uncertainty(j, t)] = 0.0;
      }
    }
  }
  const Eigen::VectorXd x0 = start_state(scenario, layout_.num_modelled_targets());
  for (int i = 0; i < layout_.num_states(); ++i) {
    if (!layout_.holds(0, i)) continue;
    lower[layout_.state(0, i)] = x0[i];
    upper[layout_.state(0, i)] = x0[i];
  }
  for (int uav = 1; uav < layout_.num_uavs(); ++uav) {
    const Eigen::VectorXd start = start_state(uav_scenario(scenario, uav), 0);
    for (int i = 0; i < Layout::kNumUavStates; ++i) {
      lower[layout_.uav_state(0, uav, i)] = start[i];
      upper[layout_.uav_state(0, uav, i)] = start[i];
    }
  }
  // A window that opens after the start opens on the closed form's value (nlp/target_windows.hpp).
  const Mesh mesh = scenario.horizon.node_mesh();
  for (int t = 0; t < layout_.num_modelled_targets(); ++t) {
    const NodeWindow& window = layout_.window(t);
    if (window.empty() || window.first == 0) continue;
    const UncertaintyModel& model = scenario.targets[static_cast<std::size_t>(t)].uncertainty;
    const double u = route::free_uncertainty(model, model.initial, mesh.time_s(window.first));
    lower[layout_.uncertainty(window.first, t)] = u;
    upper[layout_.uncertainty(window.first, t)] = u;
  }
  for (const int t : scenario.uncertainty_bounded_targets) {
    const NodeWindow& window = layout_.window(t);
    if (window.empty()) continue;
    const UncertaintyModel& model = scenario.targets[static_cast<std::size_t>(t)].uncertainty;
    upper[layout_.uncertainty(window.last, t)] = observation_bound(
        model, mesh.time_s(window.first), mesh.time_s(window.last), scenario.bounds.speed_max_mps);
  }
  const std::vector<ApproachHeading> approaches = approach_headings(scenario, layout_);
  for (std::size_t uav = 0; uav < approaches.size(); ++uav) {
    const double start_heading =
        scenario.team.empty() ? scenario.start.heading_rad : scenario.team[uav].start.heading_rad;
    bound_heading_near(approaches[uav],
                       reference ? (*reference)[approaches[uav].variable] : start_heading, lower,
                       upper);
  }
}

double CollocationNlp::max_constraint_violation(const Eigen::VectorXd& g) const {
  double violation = 0.0;
  for (Eigen::Index row = 0; row < g.size(); ++row) {
    violation = std::max({violation, g_lower_[row] - g[row], g[row] - g_upper_[row]});
  }
  return violation;
}

kkt::StageMap CollocationNlp::stage_map() const {
  kkt::StageMap map;
  map.num_stages = layout_.num_stages();
  for (int i = 0; i < layout_.num_variables(); ++i) {
    map.variable_stage.push_back(layout_.variable_stage(i));
    map.variable_fixed.push_back(z_lower_[i] == z_upper_[i] ? 1 : 0);
  }
  for (int row = 0; row < layout_.num_constraints(); ++row) {
    map.constraint_stage.push_back(layout_.constraint_stage(row));
    map.constraint_equality.push_back(g_lower_[row] == g_upper_[row] ? 1 : 0);
  }
  return map;
}

void CollocationNlp::set_starting_point(const Eigen::VectorXd& z,
                                        const Eigen::VectorXd& constraint_mult,
                                        const Eigen::VectorXd& lower_mult,
                                        const Eigen::VectorXd& upper_mult) {
  start_z_ = z;
  if (z.size() == layout_.num_variables()) {
    for (const ApproachHeading& approach : approaches_) {
      bound_heading_near(approach, z[approach.variable], z_lower_, z_upper_);
    }
  }
  start_constraint_mult_ = constraint_mult;
  start_lower_mult_ = lower_mult;
  start_upper_mult_ = upper_mult;
}

bool CollocationNlp::objective(const double* z, double& value) const {
  ObjectiveValue visitor{z};
  for_each_objective_term(layout_, params_, visitor);
  value = visitor.value + params_.objective_constant();
  return std::isfinite(value);
}

bool CollocationNlp::objective_gradient(const double* z, double* gradient) const {
  std::fill(gradient, gradient + layout_.num_variables(), 0.0);
  ObjectiveGradient visitor{z, gradient};
  for_each_objective_term(layout_, params_, visitor);
  return all_finite(gradient, layout_.num_variables());
}

bool CollocationNlp::constraints(const double* z, double* g) const {
  ConstraintValues visitor{z, g};
  for_each_constraint_block(layout_, params_, visitor);
  return all_finite(g, layout_.num_constraints());
}

bool CollocationNlp::jacobian_values(const double* z, double* values) const {
  JacobianValues visitor{z, values};
  for_each_constraint_block(layout_, params_, visitor);
  return all_finite(values, static_cast<int>(sparsity_.jacobian_rows.size()));
}

bool CollocationNlp::hessian_values(const double* z, double objective_factor, const double* lambda,
                                    double* values) const {
  const int nnz = static_cast<int>(sparsity_.hessian_rows.size());
  std::fill(values, values + nnz, 0.0);
  HessianValues visitor{z,
                        objective_factor,
                        lambda,
                        values,
                        sparsity_.hessian_destination.data(),
                        hessian_scratch_.data()};
  for_each_block(layout_, params_, visitor);
  return all_finite(values, nnz);
}

bool CollocationNlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                                  Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) {
  n = layout_.num_variables();
  m = layout_.num_constraints();
  nnz_jac_g = static_cast<Ipopt::Index>(sparsity_.jacobian_rows.size());
  nnz_h_lag = static_cast<Ipopt::Index>(sparsity_.hessian_rows.size());
  index_style = C_STYLE;
  return true;
}

bool CollocationNlp::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u,
                                     Ipopt::Index m, Ipopt::Number* g_l, Ipopt::Number* g_u) {
  std::copy(z_lower_.data(), z_lower_.data() + n, x_l);
  std::copy(z_upper_.data(), z_upper_.data() + n, x_u);
  std::copy(g_lower_.data(), g_lower_.data() + m, g_l);
  std::copy(g_upper_.data(), g_upper_.data() + m, g_u);
  return true;
}

bool CollocationNlp::get_scaling_parameters(Ipopt::Number& obj_scaling, bool& use_x_scaling,
                                            Ipopt::Index n, Ipopt::Number* x_scaling,
                                            bool& use_g_scaling, Ipopt::Index m,
                                            Ipopt::Number* g_scaling) {
  const Eigen::VectorXd variables = layout_.variable_scaling(sizes_);
  const Eigen::VectorXd constraints = layout_.constraint_scaling(sizes_);
  if (variables.size() != n || constraints.size() != m || start_z_.size() != n) return false;
  Eigen::VectorXd gradient(n);
  if (!objective_gradient(start_z_.data(), gradient.data())) return false;
  obj_scaling = objective_scaling(gradient, variables, z_lower_, z_upper_);
  use_x_scaling = true;
  use_g_scaling = true;
  std::copy(variables.data(), variables.data() + n, x_scaling);
  std::copy(constraints.data(), constraints.data() + m, g_scaling);
  return true;
}

bool CollocationNlp::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                                        Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m,
                                        bool init_lambda, Ipopt::Number* lambda) {
  if (init_x) {
    if (start_z_.size() != n) return false;
    std::copy(start_z_.data(), start_z_.data() + n, x);
  }
  if (init_z) {
    if (start_lower_mult_.size() != n || start_upper_mult_.size() != n) return false;
    std::copy(start_lower_mult_.data(), start_lower_mult_.data() + n, z_L);
    std::copy(start_upper_mult_.data(), start_upper_mult_.data() + n, z_U);
  }
  if (init_lambda) {
    if (start_constraint_mult_.size() != m) return false;
    std::copy(start_constraint_mult_.data(), start_constraint_mult_.data() + m, lambda);
  }
  return true;
}

bool CollocationNlp::eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) {
  ScopedTimer timer(evaluation_wall_time_s_);
  return objective(x, obj_value);
}

bool CollocationNlp::eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool,
                                 Ipopt::Number* grad_f) {
  ScopedTimer timer(evaluation_wall_time_s_);
  return objective_gradient(x, grad_f);
}

bool CollocationNlp::eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index,
                            Ipopt::Number* g) {
  ScopedTimer timer(evaluation_wall_time_s_);
  return constraints(x, g);
}

bool CollocationNlp::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index,
                                Ipopt::Index, Ipopt::Index* iRow, Ipopt::Index* jCol,
                                Ipopt::Number* values) {
  ScopedTimer timer(evaluation_wall_time_s_);
  if (values == nullptr) {
    std::copy(sparsity_.jacobian_rows.begin(), sparsity_.jacobian_rows.end(), iRow);
    std::copy(sparsity_.jacobian_cols.begin(), sparsity_.jacobian_cols.end(), jCol);
    return true;
  }
  return jacobian_values(x, values);
}

bool CollocationNlp::eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number obj_factor,
                            Ipopt::Index, const Ipopt::Number* lambda, bool, Ipopt::Index,
                            Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  ScopedTimer timer(evaluation_wall_time_s_);
  if (values == nullptr) {
    std::copy(sparsity_.hessian_rows.begin(), sparsity_.hessian_rows.end(), iRow);
    std::copy(sparsity_.hessian_cols.begin(), sparsity_.hessian_cols.end(), jCol);
    return true;
  }
  return hessian_values(x, obj_factor, lambda, values);
}

void CollocationNlp::finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n,
                                       const Ipopt::Number* x, const Ipopt::Number* z_L,
                                       const Ipopt::Number* z_U, Ipopt::Index m,
                                       const Ipopt::Number* g, const Ipopt::Number* lambda,
                                       Ipopt::Number obj_value, const Ipopt::IpoptData*,
                                       Ipopt::IpoptCalculatedQuantities*) {
  result_.status = status;
  result_.z = Eigen::Map<const Eigen::VectorXd>(x, n);
  result_.lower_bound_multipliers = Eigen::Map<const Eigen::VectorXd>(z_L, n);
  result_.upper_bound_multipliers = Eigen::Map<const Eigen::VectorXd>(z_U, n);
  result_.g = Eigen::Map<const Eigen::VectorXd>(g, m);
  result_.constraint_multipliers = Eigen::Map<const Eigen::VectorXd>(lambda, m);
  result_.objective_value = obj_value;
}

}  // namespace iceplan
