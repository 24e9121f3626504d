// The parameter tuples of every kernel instance of one NLP: segment length, wind, target
// positions at node and collocation times, uncertainty constants, weights. Sized once for a
// Layout; assign() refreshes the values (online planning) without reallocating.
#pragma once

#include <algorithm>
#include <array>
#include <vector>

#include "iceplan/dynamics.hpp"
#include "iceplan/scenario.hpp"
#include "nlp/generated/kernel_list.hpp"
#include "nlp/layout.hpp"

namespace iceplan {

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
  const double* uncertainty_term() const { return uncertainty_level_.data(); }
  const double* input_effort() const { return effort_.data(); }

 private:
  static constexpr int kUavStride = generated::UavDefect::kNumParams;
  static constexpr int kTargetStride = generated::UncertaintyDefect::kNumParams;

  int num_segments_;
  int num_modelled_targets_;
  int num_objective_targets_;
  ObjectiveKind objective_kind_;
  std::vector<double> uav_;
  std::vector<double> target_;
  std::vector<double> distance_;
  std::array<double, generated::UncertaintyLevel::kNumParams> uncertainty_level_{};
  std::array<double, generated::InputEffort::kNumParams> effort_{};
};

}  // namespace iceplan
