#include "nlp/kernel_params.hpp"

#include <stdexcept>

namespace iceplan {

KernelParameters::KernelParameters(const Scenario& scenario, const Layout& layout)
    : num_segments_(layout.num_segments()),
      num_modelled_targets_(layout.num_modelled_targets()),
      num_objective_targets_(static_cast<int>(scenario.targets.size())),
      objective_kind_(scenario.objective.kind),
      uav_(static_cast<std::size_t>(num_segments_ * kUavStride)),
      target_(static_cast<std::size_t>(num_segments_ * num_modelled_targets_ * kTargetStride)),
      distance_(
          static_cast<std::size_t>(layout.num_nodes() * num_objective_targets_ * kDistanceStride)) {
  assign(scenario);
}

void KernelParameters::assign(const Scenario& scenario) {
  if (scenario.horizon.segments != num_segments_ ||
      scenario.num_modelled_targets() != num_modelled_targets_ ||
      static_cast<int>(scenario.targets.size()) != num_objective_targets_ ||
      scenario.objective.kind != objective_kind_) {
    throw std::invalid_argument("KernelParameters::assign: the scenario changed shape");
  }
  const double T = scenario.horizon.segment_length_s;
  const Wind wind = scenario.planner.wind_known ? scenario.wind : Wind{};
  for (int s = 0; s < num_segments_; ++s) {
    double* p = &uav_[s * kUavStride];
    p[0] = T;
    p[1] = wind.north_mps;
    p[2] = wind.east_mps;
  }
  // Target positions as the planner believes them, at node and collocation times.
  const std::vector<TargetMotion> beliefs = planner_targets(scenario);
  for (int s = 0; s < num_segments_; ++s) {
    const double t0 = s * T, tc = (s + 0.5) * T, t1 = (s + 1) * T;
    for (int t = 0; t < num_modelled_targets_; ++t) {
      const TargetMotion& b = beliefs[t];
      double* p = &target_[(s * num_modelled_targets_ + t) * kTargetStride];
      // [T wind_N wind_E TN0 TE0 TNc TEc TN1 TE1 alpha b k gamma eps]
      const double values[kTargetStride] = {T,
                                            wind.north_mps,
                                            wind.east_mps,
                                            b.north_at(t0),
                                            b.east_at(t0),
                                            b.north_at(tc),
                                            b.east_at(tc),
                                            b.north_at(t1),
                                            b.east_at(t1),
                                            b.uncertainty.alpha,
                                            b.uncertainty.b,
                                            b.uncertainty.k,
                                            b.uncertainty.gamma,
                                            kDistanceSmoothing_m};
      for (int i = 0; i < kTargetStride; ++i) p[i] = values[i];
    }
  }
  const Weights& w = scenario.objective.weights;
  for (int j = 0; j <= num_segments_; ++j) {
    for (int t = 0; t < num_objective_targets_; ++t) {
      const TargetMotion& b = beliefs[t];
      double* p = &distance_[(j * num_objective_targets_ + t) * kDistanceStride];
      const double tj = j * T;
      // Quadratic: [TN TE w]; norm: [TN TE eps w]; exponential: [TN TE eps k w].
      p[0] = b.north_at(tj);
      p[1] = b.east_at(tj);
      switch (objective_kind_) {
        case ObjectiveKind::kQuadratic:
          p[2] = w.target;
          break;
        case ObjectiveKind::kNorm:
          p[2] = kDistanceSmoothing_m;
          p[3] = w.target;
          break;
        case ObjectiveKind::kExponential:
          p[2] = kDistanceSmoothing_m;
          p[3] = scenario.targets[t].exponential_k;
          p[4] = w.target;
          break;
        case ObjectiveKind::kUncertainty:
          break;
      }
    }
  }
  uncertainty_weight_ = w.target;
  effort_ = {w.accel, w.bank};
}

}  // namespace iceplan
