#include "nlp/layout.hpp"

#include <stdexcept>

namespace iceplan {

Layout::Layout(int num_segments, int num_modelled_targets, int num_zones, bool recovery)
    : num_segments_(num_segments),
      num_modelled_targets_(num_modelled_targets),
      num_zones_(num_zones),
      recovery_(recovery) {
  if (num_segments <= 0) throw std::invalid_argument("Layout: num_segments must be > 0");
  if (num_modelled_targets < 0) throw std::invalid_argument("Layout: negative target count");
  if (num_zones < 0) throw std::invalid_argument("Layout: negative zone count");
}

Layout::Size Layout::size_of(double num_segments, double num_modelled_targets, double num_zones,
                             bool recovery) {
  const double states = kNumUavStates + num_modelled_targets;
  const double node = states + kNumInputs;
  const double path_rows_per_segment = 2 * num_zones + (recovery ? 1 : 0);
  Size size;
  size.variables = (num_segments + 1) * node;
  size.constraints = num_segments * (states + path_rows_per_segment);
  size.stages = num_segments + 1;
  size.stage_rows = node + states + path_rows_per_segment;
  return size;
}

int Layout::constraint_stage(int g_row) const {
  if (is_defect_row(g_row)) return g_row / num_states() + 1;
  if (recovery_ && g_row >= recovery_row(1)) return g_row - recovery_row(1) + 1;
  const int zone_row = g_row - num_defects();
  // Node rows are numbered from node 1; a midpoint row of segment s touches node s + 1.
  const int block = zone_row / num_zones_;
  return block < num_segments_ ? block + 1 : block - num_segments_ + 1;
}

namespace {

// The size of state i of the model's order (iceplan/dynamics.hpp).
double state_size(const QuantitySizes& sizes, int i) {
  switch (i) {
    case Layout::kNorth:
    case Layout::kEast:
      return sizes.position_m;
    case Layout::kSpeed:
      return sizes.speed_mps;
    case Layout::kHeading:
      return sizes.heading_rad;
    default:
      return sizes.uncertainty.at(static_cast<std::size_t>(i - Layout::kNumUavStates));
  }
}

// Nodes s and s+1's UAV states and inputs, in the places kernel K names.
template <class K>
Locals<K> segment_locals(const Layout& layout, int segment) {
  Locals<K> locals{};
  for (const UavLocal& entry : segment_uav_locals<K>()) {
    const int node = segment + entry.node;
    locals[entry.local] =
        entry.is_input ? layout.input(node, entry.index) : layout.state(node, entry.index);
  }
  return locals;
}

}  // namespace

Eigen::VectorXd Layout::variable_scaling(const QuantitySizes& sizes) const {
  Eigen::VectorXd scaling(num_variables());
  for (int j = 0; j < num_nodes(); ++j) {
    for (int i = 0; i < num_states(); ++i) scaling[state(j, i)] = 1.0 / state_size(sizes, i);
    scaling[input(j, kAccel)] = 1.0 / sizes.accel_mps2;
    scaling[input(j, kBank)] = 1.0 / sizes.bank_rad;
  }
  return scaling;
}

Eigen::VectorXd Layout::constraint_scaling(const QuantitySizes& sizes) const {
  Eigen::VectorXd scaling = Eigen::VectorXd::Ones(num_constraints());
  for (int s = 0; s < num_segments_; ++s) {
    for (int i = 0; i < num_states(); ++i) scaling[defect_row(s, i)] = 1.0 / state_size(sizes, i);
  }
  return scaling;
}

Locals<generated::ZoneAtMidpoint> Layout::midpoint_locals(int segment) const {
  return segment_locals<generated::ZoneAtMidpoint>(*this, segment);
}

Locals<generated::UavDefect> Layout::uav_locals(int segment) const {
  return segment_locals<generated::UavDefect>(*this, segment);
}

Locals<generated::UncertaintyDefect> Layout::target_locals(int segment, int target) const {
  using generated::UncertaintyDefect;
  Locals<UncertaintyDefect> locals = segment_locals<UncertaintyDefect>(*this, segment);
  locals[UncertaintyDefect::kLocalUncertainty0] = uncertainty(segment, target);
  locals[UncertaintyDefect::kLocalUncertainty1] = uncertainty(segment + 1, target);
  return locals;
}

}  // namespace iceplan
