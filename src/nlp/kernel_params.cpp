#include "nlp/kernel_params.hpp"

#include "iceplan/dynamics.hpp"
#include "iceplan/team.hpp"
#include "route/uncertainty_growth.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace iceplan {

int recovery_node(const Scenario& scenario) {
  const int S = scenario.horizon.segments;
  if (!scenario.recovery || !scenario.recovery->within_s) return S;
  const Mesh mesh = scenario.horizon.node_mesh();
  if (mesh.is_uniform()) {
    const double node =
        std::round(*scenario.recovery->within_s / scenario.horizon.segment_length_s);
    return static_cast<int>(std::clamp(node, 1.0, static_cast<double>(S)));
  }
  return std::max(1, mesh.nearest_node(*scenario.recovery->within_s));
}

double effective_bank_weight(const Scenario& scenario) {
  const Objective& objective = scenario.objective;
  const double given = objective.weights.bank;
  if (objective.kind != ObjectiveKind::kUncertainty || objective.min_bank_share <= 0.0) {
    return given;
  }
  // The flight's duration, not segments * segment_length_s: a refined pass has more segments
  // of the same nominal length, and its floor must be the first pass's (the same objective).
  const double horizon_s = scenario.horizon.duration_s();
  double mean_uncertainty = 0.0;
  for (const TargetMotion& target : planner_targets(scenario)) {
    const UncertaintyModel& m = target.uncertainty;
    mean_uncertainty += route::free_uncertainty_integral(m, m.initial, horizon_s) / horizon_s;
  }
  const double bank_bound =
      std::max(std::abs(scenario.bounds.bank_min_rad), std::abs(scenario.bounds.bank_max_rad));
  const double floor = objective.min_bank_share * objective.weights.target * mean_uncertainty /
                       (bank_bound * bank_bound);
  return std::isfinite(floor) ? std::max(given, floor) : given;
}

KernelParameters::KernelParameters(const Scenario& scenario, const Layout& layout)
    : num_segments_(layout.num_segments()),
      num_modelled_targets_(layout.num_modelled_targets()),
      num_objective_targets_(static_cast<int>(scenario.targets.size())),
      num_zones_(layout.num_zones()),
      has_recovery_(layout.has_recovery()),
      num_pairs_(layout.num_uav_pairs()),
      objective_kind_(scenario.objective.kind),
      uav_(static_cast<std::size_t>(num_segments_ * kUavStride)),
      target_(static_cast<std::size_t>(num_segments_ * num_modelled_targets_ * kTargetStride)),
      distance_(
          static_cast<std::size_t>(layout.num_nodes() * num_objective_targets_ * kDistanceStride)),
      zone_node_(static_cast<std::size_t>(layout.num_nodes() * num_zones_ * kZoneNodeStride)),
      zone_midpoint_(static_cast<std::size_t>(num_segments_ * num_zones_ * kZoneMidpointStride)),
      recovery_(has_recovery_ ? static_cast<std::size_t>(layout.num_nodes() * kZoneNodeStride) : 0),
      visit_(static_cast<std::size_t>(layout.num_visits() * kZoneNodeStride)),
      separation_node_(
          static_cast<std::size_t>(layout.num_nodes() * num_pairs_ * kSeparationNodeStride)),
      separation_midpoint_(
          static_cast<std::size_t>(num_segments_ * num_pairs_ * kSeparationMidpointStride)),
      uncertainty_level_(static_cast<std::size_t>(layout.num_nodes() * num_modelled_targets_ *
                                                  kUncertaintyLevelStride)),
      effort_(static_cast<std::size_t>(layout.num_nodes() * kEffortStride)),
      windows_(layout.windows()) {
  for (int v = 0; v < layout.num_visits(); ++v) visit_nodes_.push_back(layout.visit_node(v));
  for (int p = 0; p < num_pairs_; ++p) pairs_.push_back(layout.uav_pair(p));
  assign(scenario);
}

void KernelParameters::assign(const Scenario& scenario) {
  if (scenario.horizon.segments != num_segments_ ||
      scenario.num_modelled_targets() != num_modelled_targets_ ||
      static_cast<int>(scenario.targets.size()) != num_objective_targets_ ||
      scenario.objective.kind != objective_kind_ ||
      static_cast<int>(scenario.zones.size()) != num_zones_ ||
      (scenario.recovery.has_value() && scenario.vessel.has_value()) != has_recovery_ ||
      scenario.required_visits.size() != visit_nodes_.size() ||
      (num_pairs_ > 0 &&
       static_cast<int>(scenario.team.size()) * (static_cast<int>(scenario.team.size()) - 1) / 2 !=
           num_pairs_)) {
    throw std::invalid_argument("KernelParameters::assign: the scenario changed shape");
  }
  using generated::ExponentialDistance;
  using generated::InputEffort;
  using generated::NormDistance;
  using generated::QuadraticDistance;
  using generated::UavDefect;
  using generated::UncertaintyDefect;
  using generated::UncertaintyLevel;
  const Mesh mesh = scenario.horizon.node_mesh();
  const Wind wind = scenario.planner.wind_known ? scenario.wind : Wind{};
  for (int s = 0; s < num_segments_; ++s) {
    double* p = &uav_[s * kUavStride];
    p[UavDefect::kParamSegmentLength] = mesh.length_s(s);
    p[UavDefect::kParamWindNorth] = wind.north_mps;
    p[UavDefect::kParamWindEast] = wind.east_mps;
  }
  // Target positions as the planner believes them, at node and collocation times.
  const std::vector<TargetMotion> beliefs = planner_targets(scenario);
  for (int s = 0; s < num_segments_; ++s) {
    const double t0 = mesh.time_s(s), tc = mesh.midpoint_s(s), t1 = mesh.time_s(s + 1);
    for (int t = 0; t < num_modelled_targets_; ++t) {
      const TargetMotion& b = beliefs[t];
      double* p = &target_[(s * num_modelled_targets_ + t) * kTargetStride];
      p[UncertaintyDefect::kParamSegmentLength] = mesh.length_s(s);
      p[UncertaintyDefect::kParamWindNorth] = wind.north_mps;
      p[UncertaintyDefect::kParamWindEast] = wind.east_mps;
      p[UncertaintyDefect::kParamTargetNorth0] = b.north_at(t0);
      p[UncertaintyDefect::kParamTargetEast0] = b.east_at(t0);
      p[UncertaintyDefect::kParamTargetNorthMid] = b.north_at(tc);
      p[UncertaintyDefect::kParamTargetEastMid] = b.east_at(tc);
      p[UncertaintyDefect::kParamTargetNorth1] = b.north_at(t1);
      p[UncertaintyDefect::kParamTargetEast1] = b.east_at(t1);
      p[UncertaintyDefect::kParamAlpha] = b.uncertainty.alpha;
      p[UncertaintyDefect::kParamB] = b.uncertainty.b;
      p[UncertaintyDefect::kParamK] = b.uncertainty.k;
      p[UncertaintyDefect::kParamGamma] = b.uncertainty.gamma;
      p[UncertaintyDefect::kParamSmoothing] = kDistanceSmoothing_m;
    }
  }
  const Weights& w = scenario.objective.weights;
  const double bank_weight = effective_bank_weight(scenario);
  for (int j = 0; j <= num_segments_; ++j) {
    const double weight = mesh.node_weight(j, scenario.horizon.segment_length_s);
    for (int t = 0; t < num_objective_targets_; ++t) {
      const TargetMotion& b = beliefs[t];
      double* p = &distance_[(j * num_objective_targets_ + t) * kDistanceStride];
      const double tj = mesh.time_s(j);
      switch (objective_kind_) {
        case ObjectiveKind::kQuadratic:
          p[QuadraticDistance::kParamTargetNorth] = b.north_at(tj);
          p[QuadraticDistance::kParamTargetEast] = b.east_at(tj);
          p[QuadraticDistance::kParamWeight] = weight * w.target;
          break;
        case ObjectiveKind::kNorm:
          p[NormDistance::kParamTargetNorth] = b.north_at(tj);
          p[NormDistance::kParamTargetEast] = b.east_at(tj);
          p[NormDistance::kParamSmoothing] = kDistanceSmoothing_m;
          p[NormDistance::kParamWeight] = weight * w.target;
          break;
        case ObjectiveKind::kExponential:
          p[ExponentialDistance::kParamTargetNorth] = b.north_at(tj);
          p[ExponentialDistance::kParamTargetEast] = b.east_at(tj);
          p[ExponentialDistance::kParamSmoothing] = kDistanceSmoothing_m;
          p[ExponentialDistance::kParamK] = scenario.targets[t].exponential_k;
          p[ExponentialDistance::kParamWeight] = weight * w.target;
          break;
        case ObjectiveKind::kUncertainty:
          break;
      }
    }
  }
  // Zones and the recovery circle about the vessel, as known (the crew's own plan): centres at
  // node and collocation times.
  using generated::ZoneAtMidpoint;
  using generated::ZoneAtNode;
  auto place = [](double* p, int north, int east, int inverse, double centre_north,
                  double centre_east, double radius_m) {
    p[north] = centre_north;
    p[east] = centre_east;
    p[inverse] = 1.0 / (radius_m * radius_m);
  };
  for (int z = 0; z < num_zones_; ++z) {
    const Zone& zone = scenario.zones[static_cast<std::size_t>(z)];
    const double r = zone.planning_radius_m();
    for (int j = 0; j <= num_segments_; ++j) {
      place(&zone_node_[(j * num_zones_ + z) * kZoneNodeStride], ZoneAtNode::kParamCentreNorth,
            ZoneAtNode::kParamCentreEast, ZoneAtNode::kParamInverseRadiusSquared,
            zone.north_at(mesh.time_s(j)), zone.east_at(mesh.time_s(j)), r);
    }
    for (int s = 0; s < num_segments_; ++s) {
      double* p = &zone_midpoint_[(s * num_zones_ + z) * kZoneMidpointStride];
      p[ZoneAtMidpoint::kParamSegmentLength] = mesh.length_s(s);
      p[ZoneAtMidpoint::kParamWindNorth] = wind.north_mps;
      p[ZoneAtMidpoint::kParamWindEast] = wind.east_mps;
      place(p, ZoneAtMidpoint::kParamCentreNorth, ZoneAtMidpoint::kParamCentreEast,
            ZoneAtMidpoint::kParamInverseRadiusSquared, zone.north_at(mesh.midpoint_s(s)),
            zone.east_at(mesh.midpoint_s(s)), r);
    }
  }
  if (has_recovery_) {
    const int at_node = recovery_node(scenario);
    for (int j = 0; j <= num_segments_; ++j) {
      double* p = &recovery_[j * kZoneNodeStride];
      place(p, ZoneAtNode::kParamCentreNorth, ZoneAtNode::kParamCentreEast,
            ZoneAtNode::kParamInverseRadiusSquared, scenario.vessel->north_at(mesh.time_s(j)),
            scenario.vessel->east_at(mesh.time_s(j)), scenario.recovery->radius_m);
      if (j != at_node) p[ZoneAtNode::kParamInverseRadiusSquared] = 0.0;
    }
  }
  for (std::size_t v = 0; v < visit_nodes_.size(); ++v) {
    const RequiredVisit& visit = scenario.required_visits[v];
    const TargetMotion& target = beliefs[static_cast<std::size_t>(visit.target)];
    const double t_s = mesh.time_s(visit_nodes_[v]);
    place(&visit_[v * kZoneNodeStride], ZoneAtNode::kParamCentreNorth, ZoneAtNode::kParamCentreEast,
          ZoneAtNode::kParamInverseRadiusSquared, target.north_at(t_s), target.east_at(t_s),
          visit.radius_m);
  }
  using generated::SeparationAtMidpoint;
  using generated::SeparationAtNode;
  for (int p = 0; p < num_pairs_; ++p) {
    const std::pair<int, int> pair = pairs_[static_cast<std::size_t>(p)];
    const auto inverse_square = [&](double t_s) {
      const double r = planned_separation_radius_m(scenario, pair.first, pair.second, t_s);
      return 1.0 / (r * r);
    };
    for (int j = 0; j <= num_segments_; ++j) {
      separation_node_[(j * num_pairs_ + p) * kSeparationNodeStride +
                       SeparationAtNode::kParamInverseRadiusSquared] =
          inverse_square(mesh.time_s(j));
    }
    for (int s = 0; s < num_segments_; ++s) {
      double* q = &separation_midpoint_[(s * num_pairs_ + p) * kSeparationMidpointStride];
      q[SeparationAtMidpoint::kParamSegmentLength] = mesh.length_s(s);
      q[SeparationAtMidpoint::kParamWindNorth] = wind.north_mps;
      q[SeparationAtMidpoint::kParamWindEast] = wind.east_mps;
      q[SeparationAtMidpoint::kParamInverseRadiusSquared] = inverse_square(mesh.midpoint_s(s));
    }
  }
  for (int j = 0; j <= num_segments_; ++j) {
    const double weight = mesh.node_weight(j, scenario.horizon.segment_length_s);
    for (int t = 0; t < num_modelled_targets_; ++t) {
      uncertainty_level_[(j * num_modelled_targets_ + t) * kUncertaintyLevelStride +
                         UncertaintyLevel::kParamWeight] = weight * w.target;
    }
    double* effort = &effort_[j * kEffortStride];
    effort[InputEffort::kParamWeightAccel] = weight * w.accel;
    effort[InputEffort::kParamWeightBank] = weight * bank_weight;
  }
  // Outside a target's window its uncertainty follows the closed form (nlp/target_windows.hpp):
  // from U(0) before the window, a constant; after it U_j = c_j U_last + o_j from the window's
  // last node, whose weight takes the c_j and the constant the o_j.
  objective_constant_ = 0.0;
  if (objective_kind_ == ObjectiveKind::kUncertainty) {
    for (int t = 0; t < num_modelled_targets_; ++t) {
      const NodeWindow& window = windows_[static_cast<std::size_t>(t)];
      if (window.first == 0 && window.last == num_segments_) continue;
      const UncertaintyModel& model = beliefs[static_cast<std::size_t>(t)].uncertainty;
      const auto weight = [&](int j) {
        return w.target * mesh.node_weight(j, scenario.horizon.segment_length_s);
      };
      for (int j = 0; j <= num_segments_; ++j) {
        if (window.holds_node(j)) continue;
        if (window.empty() || j < window.first) {
          objective_constant_ +=
              weight(j) * route::free_uncertainty(model, model.initial, mesh.time_s(j));
          continue;
        }
        const double elapsed = mesh.time_s(j) - mesh.time_s(window.last);
        const double offset = route::free_uncertainty(model, 0.0, elapsed);
        const double slope = route::free_uncertainty(model, 1.0, elapsed) - offset;
        objective_constant_ += weight(j) * offset;
        uncertainty_level_[(window.last * num_modelled_targets_ + t) * kUncertaintyLevelStride +
                           UncertaintyLevel::kParamWeight] += weight(j) * slope;
      }
    }
  }
}

}  // namespace iceplan
