// The parameter tuples of every kernel instance of one NLP: segment lengths, wind, target
// positions at node and collocation times, uncertainty constants, weights. Sized once for a
// Layout; assign() refreshes the values (online planning) without reallocating. The times are
// the horizon's mesh (uniform, or refined); each node's objective terms carry the node's weight
// (Mesh::node_weight in units of horizon.segment_length_s: 1 on a uniform mesh).
#pragma once

#include <algorithm>
#include <array>
#include <utility>
#include <vector>

#include "iceplan/dynamics.hpp"
#include "iceplan/scenario.hpp"
#include "nlp/generated/kernel_list.hpp"
#include "nlp/layout.hpp"

namespace iceplan {

// The node at which the plan must be within the recovery radius of the vessel: the last, or
// the one nearest recovery.within_s (an online flight whose end is within the horizon).
int recovery_node(const Scenario& scenario);

// The bank weight the NLP uses: objective.weights.bank, raised for the uncertainty objective to
// min_bank_share * W_T * mean_t(sum_targets U_free(t)) / phi_max^2, with U_free the uncertainty
// of a target never observed (its closed form) and phi_max the larger bank bound. Per node,
// banking at phi_max then costs that share of what the targets' terms cost without observation.
// It depends on the scenario alone, so every pass of a solve optimises the same objective.
double effective_bank_weight(const Scenario& scenario);

class KernelParameters {
 public:
  // Room for the widest distance-term parameter tuple: one stride serves every kind.
  static constexpr int kDistanceStride =
      std::max({generated::QuadraticDistance::kNumParams, generated::NormDistance::kNumParams,
                generated::ExponentialDistance::kNumParams});

  KernelParameters(const Scenario& scenario, const Layout& layout);

  // Same layout, new values: start time of the plan within the scenario, target beliefs,
  // wind, weights. `scenario` must have the same segment and target counts.
  void assign(const Scenario& scenario);

  ObjectiveKind objective_kind() const { return objective_kind_; }
  int num_objective_targets() const { return num_objective_targets_; }

  const double* uav(int segment) const { return &uav_[segment * kUavStride]; }
  const double* target(int segment, int target) const {
    return &target_[(segment * num_modelled_targets_ + target) * kTargetStride];
  }
  const double* distance_term(int node, int target) const {
    return &distance_[(node * num_objective_targets_ + target) * kDistanceStride];
  }
  // Zone z's circle at node j (1..S) and at segment s's collocation point; the recovery
  // circle about the vessel at node j: binding at the recovery node, 0 (no radius) elsewhere.
  const double* zone_at_node(int node, int zone) const {
    return &zone_node_[(node * num_zones_ + zone) * kZoneNodeStride];
  }
  const double* zone_at_midpoint(int segment, int zone) const {
    return &zone_midpoint_[(segment * num_zones_ + zone) * kZoneMidpointStride];
  }
  const double* recovery(int node) const { return &recovery_[node * kZoneNodeStride]; }
  // Required visit v's circle about its target at the visit's node.
  const double* visit(int visit) const { return &visit_[visit * kZoneNodeStride]; }
  // Separation pair p (Layout::uav_pair) at node j (1..S) and at segment s's collocation point.
  const double* separation_at_node(int node, int pair) const {
    return &separation_node_[(node * num_pairs_ + pair) * kSeparationNodeStride];
  }
  const double* separation_at_midpoint(int segment, int pair) const {
    return &separation_midpoint_[(segment * num_pairs_ + pair) * kSeparationMidpointStride];
  }
  const double* uncertainty_term(int node, int target) const {
    return &uncertainty_level_[(node * num_modelled_targets_ + target) * kUncertaintyLevelStride];
  }
  // The objective's terms of the uncertainties outside their windows that do not depend on z
  // (0 without windows).
  double objective_constant() const { return objective_constant_; }
  const double* input_effort(int node) const { return &effort_[node * kEffortStride]; }

 private:
  static constexpr int kUavStride = generated::UavDefect::kNumParams;
  static constexpr int kTargetStride = generated::UncertaintyDefect::kNumParams;
  static constexpr int kZoneNodeStride = generated::ZoneAtNode::kNumParams;
  static constexpr int kZoneMidpointStride = generated::ZoneAtMidpoint::kNumParams;
  static constexpr int kUncertaintyLevelStride = generated::UncertaintyLevel::kNumParams;
  static constexpr int kEffortStride = generated::InputEffort::kNumParams;
  static constexpr int kSeparationNodeStride = generated::SeparationAtNode::kNumParams;
  static constexpr int kSeparationMidpointStride = generated::SeparationAtMidpoint::kNumParams;

  int num_segments_;
  int num_modelled_targets_;
  int num_objective_targets_;
  int num_zones_;
  bool has_recovery_;
  int num_pairs_;
  std::vector<std::pair<int, int>> pairs_;
  ObjectiveKind objective_kind_;
  std::vector<double> uav_;
  std::vector<double> target_;
  std::vector<double> distance_;
  std::vector<double> zone_node_;
  std::vector<double> zone_midpoint_;
  std::vector<double> recovery_;
  std::vector<double> visit_;
  std::vector<double> separation_node_;
  std::vector<double> separation_midpoint_;
  std::vector<int> visit_nodes_;
  std::vector<double> uncertainty_level_;  // per node and target: W_T times the node's weight
  std::vector<double> effort_;
  std::vector<NodeWindow> windows_;
  double objective_constant_ = 0.0;
};

}  // namespace iceplan
