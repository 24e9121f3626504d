// Where everything lives in the decision vector z and the constraint vector g.
//
// z is node-major: z = [x^0, u^0, x^1, u^1, ..., x^S, u^S] with
// x = [N, E, V, psi, U_t for the targets modelled at the node] and u = [a, phi] (m = 2).
// A target is modelled on the nodes of its window (NodeWindow, src/nlp/target_windows.*; by
// default every node, n = 4 + K everywhere) and its defect rows on the segments between them.
// g is segment-major: g = [d^0; ...; d^{S-1}], d^s = [uav rows N, E, V, psi; U_t of the targets
// modelled on both of its nodes],
// followed by the path rows (inequalities): every zone at nodes 1..S (node 0 is the fixed
// start, checked by the scenario loader), every zone at each segment's collocation point, and
// a recovery row at nodes 1..S, of which the parameters make one binding (the node where the
// flight is to end: S offline, earlier once an online flight's end is within the horizon) and
// the others constant 0, so that the structure never changes during a flight; and a visit row
// for each required visit, at its own node (a target's circle, as a keep-in zone at one node).
// This is the only place that does index arithmetic on z and g.
#pragma once

#include <Eigen/Core>
#include <array>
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
  Layout(int num_segments, int num_modelled_targets, int num_zones = 0, bool recovery = false,
         std::vector<NodeWindow> windows = {}, std::vector<int> visit_nodes = {});

  // The sizes of the NLP a scenario would give, in floating point so that a scenario too large
  // for int indices can be measured (and refused) before a Layout is made.
  struct Size {
    double variables;
    double constraints;
    double stages;
    double stage_rows;  // KKT rows of one stage: a node's variables, a segment's rows
  };
  static Size size_of(double num_segments, double num_modelled_targets, double num_zones,
                      bool recovery);

  int num_segments() const { return num_segments_; }
  int num_nodes() const { return num_segments_ + 1; }
  int num_modelled_targets() const { return num_modelled_targets_; }
  // The model's state count n = 4 + K; a node holds node_states(j) <= n of them.
  int num_states() const { return kNumUavStates + num_modelled_targets_; }
  // Every target on every node (no windows, or windows that span the horizon).
  bool full() const { return full_; }
  const NodeWindow& window(int target) const { return windows_[static_cast<unsigned>(target)]; }
  const std::vector<NodeWindow>& windows() const { return windows_; }
  int node_states(int node) const { return node_size(node) - kNumInputs; }
  int node_size(int node) const { return node_begin(node + 1) - node_begin(node); }
  int node_size() const { return num_states() + kNumInputs; }  // n + m, of a full layout
  int num_variables() const { return node_begin_.back(); }
  int num_zones() const { return num_zones_; }
  bool has_recovery() const { return recovery_; }
  int num_defects() const { return segment_begin_.back(); }
  int num_visits() const { return static_cast<int>(visit_nodes_.size()); }
  int visit_node(int visit) const { return visit_nodes_[static_cast<unsigned>(visit)]; }
  int num_path_rows() const {
    return 2 * num_segments_ * num_zones_ + (recovery_ ? num_segments_ : 0) + num_visits();
  }
  int num_constraints() const { return num_defects() + num_path_rows(); }

  // Index in z; state(j, i) of an uncertainty (i >= 4) that node j does not hold is -1.
  int state(int node, int i) const {
    return i < kNumUavStates ? node_begin(node) + i : uncertainty(node, i - kNumUavStates);
  }
  int input(int node, int i) const { return node_begin(node + 1) - kNumInputs + i; }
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
  int uav_rows(int segment) const { return segment_begin(segment); }  // first of 4 rows
  int target_row(int segment, int target) const {
    return target_row_[static_cast<unsigned>(segment * num_modelled_targets_ + target)];
  }
  // The targets modelled on segment s (both of its nodes), in target order.
  const std::vector<int>& segment_targets(int segment) const {
    return segment_targets_[static_cast<unsigned>(segment)];
  }

  // Writes the states of the model's full state x (n entries) that node j holds into z.
  void set_node_states(int node, const Eigen::VectorXd& x, Eigen::VectorXd& z) const;
  // The inputs of z, one row [a, phi] per node (as Solution::inputs).
  Eigen::MatrixXd inputs_of(const Eigen::VectorXd& z) const;
  // z from the model's full states and the inputs at every node (rows as Solution's).
  Eigen::VectorXd point(const Eigen::MatrixXd& states, const Eigen::MatrixXd& inputs) const;
  bool is_defect_row(int g_row) const { return g_row < num_defects(); }
  int zone_node_row(int node, int zone) const {  // node 1..S
    return num_defects() + (node - 1) * num_zones_ + zone;
  }
  int zone_midpoint_row(int segment, int zone) const {
    return num_defects() + (num_segments_ + segment) * num_zones_ + zone;
  }
  int recovery_row(int node) const {  // node 1..S
    return num_defects() + 2 * num_segments_ * num_zones_ + node - 1;
  }
  int visit_row(int visit) const {
    return num_defects() + 2 * num_segments_ * num_zones_ + (recovery_ ? num_segments_ : 0) + visit;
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
  Locals<generated::UavDefect> uav_locals(int segment) const;
  Locals<generated::UncertaintyDefect> target_locals(int segment, int target) const;
  Locals<generated::ZoneAtMidpoint> midpoint_locals(int segment) const;

  // z indices of the per-node objective terms' local tuples.
  template <class DistanceTerm>  // Quadratic-, Norm-, ExponentialDistance or ZoneAtNode
  Locals<DistanceTerm> position_locals(int node) const {
    Locals<DistanceTerm> locals{};
    locals[DistanceTerm::kLocalNorth] = state(node, kNorth);
    locals[DistanceTerm::kLocalEast] = state(node, kEast);
    return locals;
  }
  Locals<generated::InputEffort> input_locals(int node) const {
    Locals<generated::InputEffort> locals{};
    locals[generated::InputEffort::kLocalAccel] = input(node, kAccel);
    locals[generated::InputEffort::kLocalBank] = input(node, kBank);
    return locals;
  }
  Locals<generated::UncertaintyLevel> uncertainty_locals(int node, int target) const {
    Locals<generated::UncertaintyLevel> locals{};
    locals[generated::UncertaintyLevel::kLocalUncertainty] = uncertainty(node, target);
    return locals;
  }

 private:
  int num_segments_;
  int num_modelled_targets_;
  int num_zones_;
  bool recovery_;
  std::vector<NodeWindow> windows_;
  std::vector<int> visit_nodes_;
  bool full_ = true;
  std::vector<int> node_begin_;     // S + 2 entries: node j's first index in z; the last, |z|
  std::vector<int> segment_begin_;  // S + 1 entries: segment s's first defect row; the last, all
  std::vector<int> uncertainty_index_;  // (S + 1) x K, -1 where not modelled
  std::vector<int> target_row_;         // S x K, -1 where not modelled
  std::vector<std::vector<int>> segment_targets_;
};

}  // namespace iceplan
