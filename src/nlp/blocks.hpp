// The ONE traversal that replicates the generated kernels over the NLP: every constraint
// block along the block diagonal and every objective term at every node. The sparsity pass
// and each value pass are visitors of it, so they cannot disagree on order or placement.
//
// A visitor provides
//   template <Kernel K> void constraint(const Locals<K>& locals, const double* params, int
//   first_row); template <Kernel K> void objective(const Locals<K>& locals, const double* params);
#pragma once

#include "nlp/generated/objective_terms.hpp"
#include "nlp/generated/uav_defect.hpp"
#include "nlp/generated/uncertainty_defect.hpp"
#include "nlp/kernel.hpp"
#include "nlp/kernel_params.hpp"
#include "nlp/layout.hpp"

namespace iceplan {

template <class Visitor>
void for_each_constraint_block(const Layout& layout, const KernelParameters& params,
                               Visitor& visit) {
  for (int s = 0; s < layout.num_segments(); ++s) {
    visit.template constraint<generated::UavDefect>(layout.uav_locals(s), params.uav(s),
                                                    layout.uav_rows(s));
    for (int t = 0; t < layout.num_modelled_targets(); ++t) {
      visit.template constraint<generated::UncertaintyDefect>(
          layout.target_locals(s, t), params.target(s, t), layout.target_row(s, t));
    }
  }
}

template <class Visitor>
void for_each_objective_term(const Layout& layout, const KernelParameters& params, Visitor& visit) {
  for (int j = 0; j < layout.num_nodes(); ++j) {
    for (int t = 0; t < params.num_objective_targets(); ++t) {
      switch (params.objective_kind()) {
        case ObjectiveKind::kQuadratic:
          visit.template objective<generated::QuadraticDistance>(layout.position_locals(j),
                                                                 params.distance_term(j, t));
          break;
        case ObjectiveKind::kNorm:
          visit.template objective<generated::NormDistance>(layout.position_locals(j),
                                                            params.distance_term(j, t));
          break;
        case ObjectiveKind::kExponential:
          visit.template objective<generated::ExponentialDistance>(layout.position_locals(j),
                                                                   params.distance_term(j, t));
          break;
        case ObjectiveKind::kUncertainty:
          visit.template objective<generated::UncertaintyLevel>(layout.uncertainty_locals(j, t),
                                                                params.uncertainty_term());
          break;
      }
    }
    visit.template objective<generated::InputEffort>(layout.input_locals(j), params.input_effort());
  }
}

template <class Visitor>
void for_each_block(const Layout& layout, const KernelParameters& params, Visitor& visit) {
  for_each_constraint_block(layout, params, visit);
  for_each_objective_term(layout, params, visit);
}

}  // namespace iceplan
