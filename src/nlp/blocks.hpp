// The ONE traversal that replicates the generated kernels over the NLP: every constraint
// block along the block diagonal and every objective term at every node. The sparsity pass
// and each value pass are visitors of it, so they cannot disagree on order or placement.
//
// A visitor provides
//   template <Kernel K> void constraint(const Locals<K>& locals, const double* params,
//                                       int first_row);  // K a Defect- or PathKernel
//   template <Kernel K> void objective(const Locals<K>& locals, const double* params);
//                                       // K an ObjectiveKernel
#pragma once

#include "nlp/kernel.hpp"
#include "nlp/kernel_params.hpp"
#include "nlp/layout.hpp"

namespace iceplan {

// The traversal hands a kernel to a visitor only as the kind the generator lists it as, so a
// defect is never summed into the objective nor a term placed in g.
template <ConstraintKernel K, class Visitor>
void visit_constraint(Visitor& visit, const Locals<K>& locals, const double* params,
                      int first_row) {
  visit.template constraint<K>(locals, params, first_row);
}

template <ObjectiveKernel K, class Visitor>
void visit_objective(Visitor& visit, const Locals<K>& locals, const double* params) {
  visit.template objective<K>(locals, params);
}

// A team's uncertainty defects share the one-UAV kernel's parameter tuple (KernelParameters
// fills one per segment and target for every team size).
template <class K>
constexpr bool kSameTargetParameters =
    K::kNumParams == generated::UncertaintyDefect::kNumParams&& K::kParamSegmentLength ==
    generated::UncertaintyDefect::kParamSegmentLength&& K::kParamWindNorth ==
    generated::UncertaintyDefect::kParamWindNorth&& K::kParamWindEast ==
    generated::UncertaintyDefect::kParamWindEast&& K::kParamTargetNorth0 ==
    generated::UncertaintyDefect::kParamTargetNorth0&& K::kParamTargetEast0 ==
    generated::UncertaintyDefect::kParamTargetEast0&& K::kParamTargetNorthMid ==
    generated::UncertaintyDefect::kParamTargetNorthMid&& K::kParamTargetEastMid ==
    generated::UncertaintyDefect::kParamTargetEastMid&& K::kParamTargetNorth1 ==
    generated::UncertaintyDefect::kParamTargetNorth1&& K::kParamTargetEast1 ==
    generated::UncertaintyDefect::kParamTargetEast1&& K::kParamAlpha ==
    generated::UncertaintyDefect::kParamAlpha&& K::kParamB ==
    generated::UncertaintyDefect::kParamB&& K::kParamK ==
    generated::UncertaintyDefect::kParamK&& K::kParamGamma ==
    generated::UncertaintyDefect::kParamGamma&& K::kParamSmoothing ==
    generated::UncertaintyDefect::kParamSmoothing;
static_assert(kSameTargetParameters<generated::UncertaintyDefect2Uavs>);
static_assert(kSameTargetParameters<generated::UncertaintyDefect3Uavs>);
static_assert(kMaxTeamUavs == generated::UncertaintyDefect3Uavs::kNumUavs);

template <class Visitor>
void for_each_constraint_block(const Layout& layout, const KernelParameters& params,
                               Visitor& visit) {
  const int n = layout.num_uavs();
  for (int s = 0; s < layout.num_segments(); ++s) {
    for (int uav = 0; uav < n; ++uav) {
      visit_constraint<generated::UavDefect>(visit, layout.uav_locals(s, uav), params.uav(s),
                                             layout.uav_rows(s, uav));
    }
    with_uncertainty_kernel(n, [&](auto kernel) {
      using K = typename decltype(kernel)::type;
      for (const int t : layout.segment_targets(s)) {
        visit_constraint<K>(visit, layout.uncertainty_defect_locals<K>(s, t), params.target(s, t),
                            layout.target_row(s, t));
      }
    });
  }
  for (int z = 0; z < layout.num_zones(); ++z) {
    for (int j = 1; j < layout.num_nodes(); ++j) {
      for (int uav = 0; uav < n; ++uav) {
        visit_constraint<generated::ZoneAtNode>(
            visit, layout.position_locals<generated::ZoneAtNode>(j, uav), params.zone_at_node(j, z),
            layout.zone_node_row(j, z, uav));
      }
    }
    for (int s = 0; s < layout.num_segments(); ++s) {
      for (int uav = 0; uav < n; ++uav) {
        visit_constraint<generated::ZoneAtMidpoint>(visit, layout.midpoint_locals(s, uav),
                                                    params.zone_at_midpoint(s, z),
                                                    layout.zone_midpoint_row(s, z, uav));
      }
    }
  }
  if (layout.has_recovery()) {
    for (int j = 1; j < layout.num_nodes(); ++j) {
      for (int uav = 0; uav < n; ++uav) {
        visit_constraint<generated::ZoneAtNode>(
            visit, layout.position_locals<generated::ZoneAtNode>(j, uav), params.recovery(j),
            layout.recovery_row(j, uav));
      }
    }
  }
  for (int v = 0; v < layout.num_visits(); ++v) {
    visit_constraint<generated::ZoneAtNode>(
        visit,
        layout.position_locals<generated::ZoneAtNode>(layout.visit_node(v), layout.visit_uav(v)),
        params.visit(v), layout.visit_row(v));
  }
  for (int p = 0; p < layout.num_uav_pairs(); ++p) {
    for (int j = 1; j < layout.num_nodes(); ++j) {
      visit_constraint<generated::SeparationAtNode>(visit, layout.separation_locals(j, p),
                                                    params.separation_at_node(j, p),
                                                    layout.separation_node_row(j, p));
    }
    for (int s = 0; s < layout.num_segments(); ++s) {
      visit_constraint<generated::SeparationAtMidpoint>(
          visit, layout.separation_midpoint_locals(s, p), params.separation_at_midpoint(s, p),
          layout.separation_midpoint_row(s, p));
    }
  }
}

template <class Visitor>
void for_each_objective_term(const Layout& layout, const KernelParameters& params, Visitor& visit) {
  for (int j = 0; j < layout.num_nodes(); ++j) {
    for (int t = 0; t < params.num_objective_targets(); ++t) {
      switch (params.objective_kind()) {
        case ObjectiveKind::kQuadratic:
          visit_objective<generated::QuadraticDistance>(
              visit, layout.position_locals<generated::QuadraticDistance>(j),
              params.distance_term(j, t));
          break;
        case ObjectiveKind::kNorm:
          visit_objective<generated::NormDistance>(
              visit, layout.position_locals<generated::NormDistance>(j),
              params.distance_term(j, t));
          break;
        case ObjectiveKind::kExponential:
          visit_objective<generated::ExponentialDistance>(
              visit, layout.position_locals<generated::ExponentialDistance>(j),
              params.distance_term(j, t));
          break;
        case ObjectiveKind::kUncertainty:
          // Outside its window a target's uncertainty is no variable: its terms there are the
          // objective's constant and its last node's weight (KernelParameters).
          if (layout.uncertainty(j, t) >= 0) {
            visit_objective<generated::UncertaintyLevel>(visit, layout.uncertainty_locals(j, t),
                                                         params.uncertainty_term(j, t));
          }
          break;
      }
    }
    for (int uav = 0; uav < layout.num_uavs(); ++uav) {
      visit_objective<generated::InputEffort>(visit, layout.input_locals(j, uav),
                                              params.input_effort(j));
    }
  }
}

template <class Visitor>
void for_each_block(const Layout& layout, const KernelParameters& params, Visitor& visit) {
  for_each_constraint_block(layout, params, visit);
  for_each_objective_term(layout, params, visit);
}

}  // namespace iceplan
