#include "nlp/layout.hpp"

#include <algorithm>
#include <stdexcept>

namespace iceplan {

Layout::Layout(int num_segments, int num_modelled_targets, int num_zones, bool recovery,
               std::vector<NodeWindow> windows, std::vector<int> visit_nodes, int num_uavs,
               bool separation, std::vector<int> visit_uavs)
    : num_segments_(num_segments),
      num_modelled_targets_(num_modelled_targets),
      num_zones_(num_zones),
      recovery_(recovery),
      num_uavs_(num_uavs),
      separation_(separation && num_uavs > 1),
      windows_(std::move(windows)),
      visit_nodes_(std::move(visit_nodes)),
      visit_uavs_(std::move(visit_uavs)) {
  if (num_segments <= 0) throw std::invalid_argument("Layout: num_segments must be > 0");
  if (num_modelled_targets < 0) throw std::invalid_argument("Layout: negative target count");
  if (num_zones < 0) throw std::invalid_argument("Layout: negative zone count");
  if (num_uavs < 1 || num_uavs > kMaxTeamUavs) {
    throw std::invalid_argument("Layout: a team of 1 .. kMaxTeamUavs UAVs");
  }
  const int S = num_segments, K = num_modelled_targets;
  for (const int node : visit_nodes_) {
    if (node < 1 || node > S) throw std::invalid_argument("Layout: a visit beyond nodes 1..S");
  }
  if (!visit_uavs_.empty() && visit_uavs_.size() != visit_nodes_.size()) {
    throw std::invalid_argument("Layout: expected the UAV of every visit");
  }
  for (const int uav : visit_uavs_) {
    if (uav < 0 || uav >= num_uavs) throw std::invalid_argument("Layout: a visit by no UAV");
  }
  if (windows_.empty()) windows_.assign(static_cast<std::size_t>(K), NodeWindow{0, S});
  if (static_cast<int>(windows_.size()) != K) {
    throw std::invalid_argument("Layout: expected one window per modelled target");
  }
  for (const NodeWindow& w : windows_) {
    if (!w.empty() && (w.first < 0 || w.last > S)) {
      throw std::invalid_argument("Layout: a window beyond the horizon's nodes");
    }
    full_ = full_ && w.first == 0 && w.last == S;
  }
  node_begin_.resize(static_cast<std::size_t>(S + 2));
  uncertainty_index_.assign(static_cast<std::size_t>((S + 1) * K), -1);
  int next = 0;
  for (int j = 0; j <= S; ++j) {
    node_begin_[static_cast<unsigned>(j)] = next;
    next += num_uavs_ * kNumUavStates;
    for (int t = 0; t < K; ++t) {
      if (windows_[static_cast<unsigned>(t)].holds_node(j)) {
        uncertainty_index_[static_cast<unsigned>(j * K + t)] = next++;
      }
    }
    next += num_uavs_ * kNumInputs;
  }
  node_begin_[static_cast<unsigned>(S + 1)] = next;
  segment_begin_.resize(static_cast<std::size_t>(S + 1));
  target_row_.assign(static_cast<std::size_t>(S * K), -1);
  segment_targets_.resize(static_cast<std::size_t>(S));
  int row = 0;
  for (int s = 0; s < S; ++s) {
    segment_begin_[static_cast<unsigned>(s)] = row;
    row += num_uavs_ * kNumUavStates;
    for (int t = 0; t < K; ++t) {
      if (windows_[static_cast<unsigned>(t)].holds_segment(s)) {
        target_row_[static_cast<unsigned>(s * K + t)] = row++;
        segment_targets_[static_cast<unsigned>(s)].push_back(t);
      }
    }
  }
  segment_begin_[static_cast<unsigned>(S)] = row;
}

void Layout::set_node_states(int node, const Eigen::VectorXd& x, Eigen::VectorXd& z,
                             int uav) const {
  for (int i = 0; i < num_states(); ++i) {
    const int index = i < kNumUavStates ? uav_state(node, uav, i) : state(node, i);
    if (index >= 0) z[index] = x[i];
  }
}

Eigen::MatrixXd Layout::inputs_of(const Eigen::VectorXd& z, int uav) const {
  Eigen::MatrixXd inputs(num_nodes(), kNumInputs);
  for (int j = 0; j < num_nodes(); ++j) {
    for (int i = 0; i < kNumInputs; ++i) inputs(j, i) = z[uav_input(j, uav, i)];
  }
  return inputs;
}

Eigen::VectorXd Layout::point(const std::vector<Eigen::MatrixXd>& states,
                              const std::vector<Eigen::MatrixXd>& inputs) const {
  if (static_cast<int>(states.size()) != num_uavs_ ||
      static_cast<int>(inputs.size()) != num_uavs_) {
    throw std::invalid_argument("Layout::point: expected states and inputs of every UAV");
  }
  Eigen::VectorXd z = Eigen::VectorXd::Zero(num_variables());
  // The later UAVs first: the first UAV's uncertainties are the ones kept.
  for (int uav = num_uavs_ - 1; uav >= 0; --uav) {
    const auto u = static_cast<std::size_t>(uav);
    for (int j = 0; j < num_nodes(); ++j) {
      set_node_states(j, states[u].row(j).transpose(), z, uav);
      for (int i = 0; i < kNumInputs; ++i) z[uav_input(j, uav, i)] = inputs[u](j, i);
    }
  }
  return z;
}

std::pair<int, int> Layout::uav_pair(int pair) const {
  for (int a = 0, p = 0; a < num_uavs_; ++a) {
    for (int b = a + 1; b < num_uavs_; ++b, ++p) {
      if (p == pair) return {a, b};
    }
  }
  throw std::invalid_argument("Layout::uav_pair: no such pair");
}

Eigen::VectorXd Layout::point(const Eigen::MatrixXd& states, const Eigen::MatrixXd& inputs) const {
  return point(std::vector<Eigen::MatrixXd>{states}, std::vector<Eigen::MatrixXd>{inputs});
}

int Layout::variable_stage(int z_index) const {
  const auto after = std::upper_bound(node_begin_.begin(), node_begin_.end(), z_index);
  return static_cast<int>(after - node_begin_.begin()) - 1;
}

Layout::Size Layout::size_of(double num_segments, double num_modelled_targets, double num_zones,
                             bool recovery, double num_uavs) {
  const double states = num_uavs * kNumUavStates + num_modelled_targets;
  const double node = states + num_uavs * kNumInputs;
  const double pairs = num_uavs * (num_uavs - 1) / 2;
  const double path_rows_per_segment = num_uavs * (2 * num_zones + (recovery ? 1 : 0)) + 2 * pairs;
  Size size;
  size.variables = (num_segments + 1) * node;
  size.constraints = num_segments * (states + path_rows_per_segment);
  size.stages = num_segments + 1;
  size.stage_rows = node + states + path_rows_per_segment;
  return size;
}

int Layout::constraint_stage(int g_row) const {
  if (is_defect_row(g_row)) {
    const auto after = std::upper_bound(segment_begin_.begin(), segment_begin_.end(), g_row);
    return static_cast<int>(after - segment_begin_.begin());  // segment + 1
  }
  // Node rows are numbered from node 1; a midpoint row of segment s touches node s + 1.
  const auto node_of_block = [&](int block) {
    return block < num_segments_ ? block + 1 : block - num_segments_ + 1;
  };
  if (g_row >= separation_row_begin()) {
    return node_of_block((g_row - separation_row_begin()) / num_uav_pairs());
  }
  if (num_visits() > 0 && g_row >= visit_row(0)) return visit_node(g_row - visit_row(0));
  if (recovery_ && g_row >= recovery_row_begin()) {
    return (g_row - recovery_row_begin()) / num_uavs_ + 1;
  }
  return node_of_block((g_row - num_defects()) / (num_zones_ * num_uavs_));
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

// Nodes s and s+1's states and inputs of UAV `uav`, in the places kernel K names for its first
// UAV (moved by `offset`: a pair kernel's second UAV's).
template <class K>
void place_segment_locals(const Layout& layout, int segment, int uav, int offset,
                          Locals<K>& locals) {
  for (const UavLocal& entry : segment_uav_locals<K>()) {
    const int node = segment + entry.node;
    locals[entry.local + offset] = entry.is_input ? layout.uav_input(node, uav, entry.index)
                                                  : layout.uav_state(node, uav, entry.index);
  }
}

template <class K>
Locals<K> segment_locals(const Layout& layout, int segment, int uav = 0) {
  Locals<K> locals{};
  place_segment_locals<K>(layout, segment, uav, 0, locals);
  return locals;
}

}  // namespace

Eigen::VectorXd Layout::variable_scaling(const QuantitySizes& sizes) const {
  Eigen::VectorXd scaling(num_variables());
  for (int j = 0; j < num_nodes(); ++j) {
    for (int i = 0; i < num_states(); ++i) {
      if (holds(j, i)) scaling[state(j, i)] = 1.0 / state_size(sizes, i);
    }
    for (int uav = 0; uav < num_uavs_; ++uav) {
      for (int i = 0; i < kNumUavStates; ++i) {
        scaling[uav_state(j, uav, i)] = 1.0 / state_size(sizes, i);
      }
      scaling[uav_input(j, uav, kAccel)] = 1.0 / sizes.accel_mps2;
      scaling[uav_input(j, uav, kBank)] = 1.0 / sizes.bank_rad;
    }
  }
  return scaling;
}

Eigen::VectorXd Layout::constraint_scaling(const QuantitySizes& sizes) const {
  Eigen::VectorXd scaling = Eigen::VectorXd::Ones(num_constraints());
  for (int s = 0; s < num_segments_; ++s) {
    for (int i = 0; i < num_states(); ++i) {
      const int row = defect_row(s, i);
      if (row >= 0) scaling[row] = 1.0 / state_size(sizes, i);
    }
    for (int uav = 1; uav < num_uavs_; ++uav) {
      for (int i = 0; i < kNumUavStates; ++i) {
        scaling[uav_rows(s, uav) + i] = 1.0 / state_size(sizes, i);
      }
    }
  }
  return scaling;
}

Locals<generated::ZoneAtMidpoint> Layout::midpoint_locals(int segment, int uav) const {
  return segment_locals<generated::ZoneAtMidpoint>(*this, segment, uav);
}

Locals<generated::UavDefect> Layout::uav_locals(int segment, int uav) const {
  return segment_locals<generated::UavDefect>(*this, segment, uav);
}

Locals<generated::SeparationAtNode> Layout::separation_locals(int node, int pair) const {
  using generated::SeparationAtNode;
  const auto [a, b] = uav_pair(pair);
  Locals<SeparationAtNode> locals{};
  locals[SeparationAtNode::kLocalNorth] = uav_state(node, a, kNorth);
  locals[SeparationAtNode::kLocalEast] = uav_state(node, a, kEast);
  locals[SeparationAtNode::kLocalNorthUav1] = uav_state(node, b, kNorth);
  locals[SeparationAtNode::kLocalEastUav1] = uav_state(node, b, kEast);
  return locals;
}

Locals<generated::SeparationAtMidpoint> Layout::separation_midpoint_locals(int segment,
                                                                           int pair) const {
  using generated::SeparationAtMidpoint;
  const auto [a, b] = uav_pair(pair);
  Locals<SeparationAtMidpoint> locals{};
  place_segment_locals<SeparationAtMidpoint>(*this, segment, a, 0, locals);
  place_segment_locals<SeparationAtMidpoint>(*this, segment, b, SeparationAtMidpoint::kUavStride,
                                             locals);
  return locals;
}

Locals<generated::UncertaintyDefect> Layout::target_locals(int segment, int target) const {
  using generated::UncertaintyDefect;
  Locals<UncertaintyDefect> locals = segment_locals<UncertaintyDefect>(*this, segment);
  locals[UncertaintyDefect::kLocalUncertainty0] = uncertainty(segment, target);
  locals[UncertaintyDefect::kLocalUncertainty1] = uncertainty(segment + 1, target);
  return locals;
}

}  // namespace iceplan
