// Where everything lives in the decision vector z and the constraint vector g.
//
// z is node-major: z = [x^0, u^0, x^1, u^1, ..., x^S, u^S] with
// x = [N, E, V, psi, U_t for the targets modelled at the node] and u = [a, phi] (m = 2). A team
// of n UAVs (Scenario::team) holds every UAV's four states first and every UAV's inputs last:
// x = [N, E, V, psi of UAV 0, ..., of UAV n-1, U_t ...], u = [a, phi of UAV 0, ..., of n-1].
// A target is modelled on the nodes of its window (NodeWindow, src/nlp/target_windows.*; by
// default every node, n = 4 + K everywhere) and its defect rows on the segments between them.
// g is segment-major: g = [d^0; ...; d^{S-1}], d^s = [uav rows N, E, V, psi (of each UAV); U_t
// of the targets modelled on both of its nodes],
// followed by the path rows (inequalities): every zone at nodes 1..S (node 0 is the fixed
// start, checked by the scenario loader), every zone at each segment's collocation point, and
// a recovery row at nodes 1..S, of which the parameters make one binding (the node where the
// flight is to end: S offline, earlier once an online flight's end is within the horizon) and
// the others constant 0, so that the structure never changes during a flight; and a visit row
// for each required visit, at its own node (a target's circle, as a keep-in zone at one node);
// with a team every zone and recovery row is there once per UAV, and separation rows follow:
// each pair of UAVs at nodes 1..S and at each segment's collocation points.
// This is the only place that does index arithmetic on z and g.
#pragma once

#include <Eigen/Core>
#include <array>
#include <utility>
#include <vector>

#include "iceplan/dynamics.hpp"
#include "nlp/kernel.hpp"

namespace iceplan {

// A typical size of each quantity of the model (src/nlp/scaling.* says which): what one unit of
// the scaled NLP is.
struct QuantitySizes {
  double position_m = 1.0;
  double speed_mps = 1.0;
  double heading_rad = 1.0;
  std::vector<double> uncertainty;  // one per modelled target
  double accel_mps2 = 1.0;
  double bank_rad = 1.0;
};

// The nodes first .. last (inclusive) on which a target's uncertainty is a state of the NLP;
// empty (last < first + 1) when it is never one.
struct NodeWindow {
  int first = 0;
  int last = -1;
  bool empty() const { return last <= first; }
  bool holds_node(int node) const { return !empty() && node >= first && node <= last; }
  bool holds_segment(int segment) const { return !empty() && segment >= first && segment < last; }
};

class Layout {
 public:
  static constexpr int kNumUavStates = state::kNumUav;
  static constexpr int kNumInputs = input::kCount;

  // The model's order (iceplan/dynamics.hpp), named here for indexing z.
  static constexpr int kNorth = state::kNorth;
  static constexpr int kEast = state::kEast;
  static constexpr int kSpeed = state::kSpeed;
  static constexpr int kHeading = state::kHeading;
  static constexpr int kAccel = input::kAccel;
  static constexpr int kBank = input::kBank;

  // `windows`: one per modelled target, or empty for every target on every node. `visit_nodes`:
  // the node (1..S) of each visit row.
  // `num_uavs`: 1 .. kMaxTeamUavs; `separation`: rows for every pair of them; `visit_uavs`: the
  // UAV of each visit row (empty: the first UAV's, all of them).
  Layout(int num_segments, int num_modelled_targets, int num_zones = 0, bool recovery = false,
         std::vector<NodeWindow> windows = {}, std::vector<int> visit_nodes = {}, int num_uavs = 1,
         bool separation = false, std::vector<int> visit_uavs = {});

  // The sizes of the NLP a scenario would give, in floating point so that a scenario too large
  // for int indices can be measured (and refused) before a Layout is made.
  struct Size {
    double variables;
    double constraints;
    double stages;
    double stage_rows;  // KKT rows of one stage: a node's variables, a segment's rows
  };
  static Size size_of(double num_segments, double num_modelled_targets, double num_zones,
                      bool recovery, double num_uavs = 1);

  int num_segments() const { return num_segments_; }
  int num_nodes() const { return num_segments_ + 1; }
  int num_modelled_targets() const { return num_modelled_targets_; }
  int num_uavs() const { return num_uavs_; }
  int num_uav_pairs() const { return separation_ ? num_uavs_ * (num_uavs_ - 1) / 2 : 0; }
  // The two UAVs of separation pair p (0 .. num_uav_pairs() - 1): (0,1), (0,2), (1,2), ...
  std::pair<int, int> uav_pair(int pair) const;
  // One UAV's model state count n = 4 + K (a UAV and the targets' uncertainties); a node holds
  // node_states(j) <= 4 (num_uavs() - 1) + n of them.
  int num_states() const { return kNumUavStates + num_modelled_targets_; }
  // Every target on every node (no windows, or windows that span the horizon).
  bool full() const { return full_; }
  const NodeWindow& window(int target) const { return windows_[static_cast<unsigned>(target)]; }
  const std::vector<NodeWindow>& windows() const { return windows_; }
  int node_states(int node) const { return node_size(node) - kNumInputs; }
  int node_size(int node) const { return node_begin(node + 1) - node_begin(node); }
  int node_size() const {  // n + m of each UAV, of a full layout
    return num_uavs_ * (kNumUavStates + kNumInputs) + num_modelled_targets_;
  }
  int num_variables() const { return node_begin_.back(); }
  int num_zones() const { return num_zones_; }
  bool has_recovery() const { return recovery_; }
  int num_defects() const { return segment_begin_.back(); }
  int num_visits() const { return static_cast<int>(visit_nodes_.size()); }
  int visit_node(int visit) const { return visit_nodes_[static_cast<unsigned>(visit)]; }
  int visit_uav(int visit) const {
    return visit_uavs_.empty() ? 0 : visit_uavs_[static_cast<unsigned>(visit)];
  }
  int num_path_rows() const {
    return separation_row_begin() - num_defects() + 2 * num_segments_ * num_uav_pairs();
  }
  int num_constraints() const { return num_defects() + num_path_rows(); }

  // Index in z; state(j, i) of an uncertainty (i >= 4) that node j does not hold is -1. The UAV
  // states (i < 4) and the inputs are the first UAV's; uav_state and uav_input name the UAV.
  int state(int node, int i) const {
    return i < kNumUavStates ? node_begin(node) + i : uncertainty(node, i - kNumUavStates);
  }
  int input(int node, int i) const { return uav_input(node, 0, i); }
  int uav_state(int node, int uav, int i) const {
    return node_begin(node) + uav * kNumUavStates + i;
  }
  int uav_input(int node, int uav, int i) const {
    return node_begin(node + 1) - (num_uavs_ - uav) * kNumInputs + i;
  }
  int uncertainty(int node, int target) const {
    return uncertainty_index_[static_cast<unsigned>(node * num_modelled_targets_ + target)];
  }
  bool holds(int node, int i) const { return state(node, i) >= 0; }

  // Node j's values in z are the node_size(j) entries from node_begin(j) on (node-major); a
  // segment's defects in g the segment_rows(s) rows from segment_begin(s) on.
  int node_begin(int node) const { return node_begin_[static_cast<unsigned>(node)]; }
  int segment_begin(int segment) const { return segment_begin_[static_cast<unsigned>(segment)]; }
  int segment_rows(int segment) const {
    return segment_begin(segment + 1) - segment_begin(segment);
  }

  // Row in g; defect_row(s, i) of a target (i >= 4) not modelled on segment s is -1.
  int defect_row(int segment, int i) const {
    return i < kNumUavStates ? segment_begin(segment) + i : target_row(segment, i - kNumUavStates);
  }
  int uav_rows(int segment, int uav = 0) const {  // first of the UAV's 4 rows
    return segment_begin(segment) + uav * kNumUavStates;
  }
  int target_row(int segment, int target) const {
    return target_row_[static_cast<unsigned>(segment * num_modelled_targets_ + target)];
  }
  // The targets modelled on segment s (both of its nodes), in target order.
  const std::vector<int>& segment_targets(int segment) const {
    return segment_targets_[static_cast<unsigned>(segment)];
  }

  // Writes the states of UAV `uav`'s model state x (n entries: its UAV states and every
  // target's uncertainty) that node j holds into z.
  void set_node_states(int node, const Eigen::VectorXd& x, Eigen::VectorXd& z, int uav = 0) const;
  // The inputs of z, one row [a, phi] per node (as Solution::inputs), of UAV `uav`.
  Eigen::MatrixXd inputs_of(const Eigen::VectorXd& z, int uav = 0) const;
  // z from the model's full states and the inputs at every node (rows as Solution's).
  Eigen::VectorXd point(const Eigen::MatrixXd& states, const Eigen::MatrixXd& inputs) const;
  // z of a team: per UAV its model states (the uncertainties from the first UAV's) and inputs.
  Eigen::VectorXd point(const std::vector<Eigen::MatrixXd>& states,
                        const std::vector<Eigen::MatrixXd>& inputs) const;
  bool is_defect_row(int g_row) const { return g_row < num_defects(); }
  int zone_node_row(int node, int zone, int uav = 0) const {  // node 1..S
    return num_defects() + ((node - 1) * num_zones_ + zone) * num_uavs_ + uav;
  }
  int zone_midpoint_row(int segment, int zone, int uav = 0) const {
    return num_defects() + ((num_segments_ + segment) * num_zones_ + zone) * num_uavs_ + uav;
  }
  int recovery_row(int node, int uav = 0) const {  // node 1..S
    return recovery_row_begin() + (node - 1) * num_uavs_ + uav;
  }
  int visit_row(int visit) const { return visit_row_begin() + visit; }
  int separation_node_row(int node, int pair) const {  // node 1..S
    return separation_row_begin() + (node - 1) * num_uav_pairs() + pair;
  }
  int separation_midpoint_row(int segment, int pair) const {
    return separation_row_begin() + (num_segments_ + segment) * num_uav_pairs() + pair;
  }

  // Ipopt's user scaling (the scaled variable is scale * z): every entry of z by 1 / the size of
  // its quantity; every defect row of g by 1 / the size of the state it integrates (the defect
  // is a difference of that state); the path rows by 1, as (rho / r)^2 is order one already.
  Eigen::VectorXd variable_scaling(const QuantitySizes& sizes) const;
  Eigen::VectorXd constraint_scaling(const QuantitySizes& sizes) const;

  // Stages of the KKT system (src/kkt/): node j's variables and the defects of segment j - 1,
  // the last node those rows touch. Ordered by stage the KKT matrix is block-tridiagonal, and
  // every leading block is itself a KKT matrix with a full-rank Jacobian (node 0's fixed
  // states leave stage 0 with only its inputs, so segment 0's defects could not go there).
  // With windows the stages differ in size: each holds only its node's modelled targets.
  int num_stages() const { return num_nodes(); }
  int variable_stage(int z_index) const;
  // A path row joins the stage of the last node it touches, as a defect does.
  int constraint_stage(int g_row) const;

  // z indices of the kernels' local tuples for segment s (nodes s and s+1), each entry placed
  // by the kernel's name for it (src/nlp/generated/).
  Locals<generated::UavDefect> uav_locals(int segment, int uav = 0) const;
  Locals<generated::UncertaintyDefect> target_locals(int segment, int target) const;
  Locals<generated::ZoneAtMidpoint> midpoint_locals(int segment, int uav = 0) const;
  // A team's: K is UncertaintyDefect<n>Uavs for n = num_uavs() (every UAV's segment locals).
  template <class K>
  Locals<K> team_target_locals(int segment, int target) const;
  // Either: K is the kernel with_uncertainty_kernel (nlp/kernel.hpp) gives for num_uavs().
  template <class K>
  Locals<K> uncertainty_defect_locals(int segment, int target) const {
    if constexpr (requires { K::kUavStride; }) {
      return team_target_locals<K>(segment, target);
    } else {
      return target_locals(segment, target);
    }
  }
  Locals<generated::SeparationAtNode> separation_locals(int node, int pair) const;
  Locals<generated::SeparationAtMidpoint> separation_midpoint_locals(int segment, int pair) const;

  // z indices of the per-node objective terms' local tuples.
  template <class DistanceTerm>  // Quadratic-, Norm-, ExponentialDistance or ZoneAtNode
  Locals<DistanceTerm> position_locals(int node, int uav = 0) const {
    Locals<DistanceTerm> locals{};
    locals[DistanceTerm::kLocalNorth] = uav_state(node, uav, kNorth);
    locals[DistanceTerm::kLocalEast] = uav_state(node, uav, kEast);
    return locals;
  }
  Locals<generated::InputEffort> input_locals(int node, int uav = 0) const {
    Locals<generated::InputEffort> locals{};
    locals[generated::InputEffort::kLocalAccel] = uav_input(node, uav, kAccel);
    locals[generated::InputEffort::kLocalBank] = uav_input(node, uav, kBank);
    return locals;
  }
  Locals<generated::UncertaintyLevel> uncertainty_locals(int node, int target) const {
    Locals<generated::UncertaintyLevel> locals{};
    locals[generated::UncertaintyLevel::kLocalUncertainty] = uncertainty(node, target);
    return locals;
  }

 private:
  int recovery_row_begin() const {
    return num_defects() + 2 * num_segments_ * num_zones_ * num_uavs_;
  }
  int visit_row_begin() const {
    return recovery_row_begin() + (recovery_ ? num_segments_ * num_uavs_ : 0);
  }
  int separation_row_begin() const { return visit_row_begin() + num_visits(); }

  int num_segments_;
  int num_modelled_targets_;
  int num_zones_;
  bool recovery_;
  int num_uavs_;
  bool separation_;
  std::vector<NodeWindow> windows_;
  std::vector<int> visit_nodes_;
  std::vector<int> visit_uavs_;
  bool full_ = true;
  std::vector<int> node_begin_;     // S + 2 entries: node j's first index in z; the last, |z|
  std::vector<int> segment_begin_;  // S + 1 entries: segment s's first defect row; the last, all
  std::vector<int> uncertainty_index_;  // (S + 1) x K, -1 where not modelled
  std::vector<int> target_row_;         // S x K, -1 where not modelled
  std::vector<std::vector<int>> segment_targets_;
};

// UAV u's 12 segment locals sit kUavStride * u after UAV 0's (codegen/model.py's team kernels).
template <class K>
Locals<K> Layout::team_target_locals(int segment, int target) const {
  static_assert(K::kNumUavs >= 2);
  Locals<K> locals{};
  for (int uav = 0; uav < K::kNumUavs; ++uav) {
    for (const UavLocal& entry : segment_uav_locals<K>()) {
      const int node = segment + entry.node;
      locals[entry.local + uav * K::kUavStride] =
          entry.is_input ? uav_input(node, uav, entry.index) : uav_state(node, uav, entry.index);
    }
  }
  locals[K::kLocalUncertainty0] = uncertainty(segment, target);
  locals[K::kLocalUncertainty1] = uncertainty(segment + 1, target);
  return locals;
}

}  // namespace iceplan
