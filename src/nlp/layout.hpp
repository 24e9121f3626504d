// Where everything lives in the decision vector z and the constraint vector g.
//
// z is node-major: z = [x^0, u^0, x^1, u^1, ..., x^S, u^S] with
// x = [N, E, V, psi, U_0 .. U_{K-1}] (n = 4 + K) and u = [a, phi] (m = 2).
// g is segment-major: g = [d^0; ...; d^{S-1}], d^s = [uav rows N, E, V, psi; U_0 .. U_{K-1}],
// followed by the path rows (inequalities): every zone at nodes 1..S (node 0 is the fixed
// start, checked by the scenario loader), every zone at each segment's collocation point, and
// a recovery row at nodes 1..S, of which the parameters make one binding (the node where the
// flight is to end: S offline, earlier once an online flight's end is within the horizon) and
// the others constant 0, so that the structure never changes during a flight.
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

  Layout(int num_segments, int num_modelled_targets, int num_zones = 0, bool recovery = false);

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
  int num_states() const { return kNumUavStates + num_modelled_targets_; }  // n
  int node_size() const { return num_states() + kNumInputs; }               // n + m
  int num_variables() const { return num_nodes() * node_size(); }
  int num_zones() const { return num_zones_; }
  bool has_recovery() const { return recovery_; }
  int num_defects() const { return num_segments_ * num_states(); }
  int num_path_rows() const {
    return 2 * num_segments_ * num_zones_ + (recovery_ ? num_segments_ : 0);
  }
  int num_constraints() const { return num_defects() + num_path_rows(); }

  // Index in z.
  int state(int node, int i) const { return node * node_size() + i; }
  int input(int node, int i) const { return node * node_size() + num_states() + i; }
  int uncertainty(int node, int target) const { return state(node, kNumUavStates + target); }

  // Node j's values in z are the node_size() entries from state(j, 0) on (node-major); a
  // segment's defects in g the num_states() rows from defect_row(s, 0) on.
  int node_begin(int node) const { return state(node, 0); }
  int segment_begin(int segment) const { return defect_row(segment, 0); }

  // Row in g.
  int defect_row(int segment, int i) const { return segment * num_states() + i; }
  int uav_rows(int segment) const { return defect_row(segment, 0); }  // first of 4 rows
  int target_row(int segment, int target) const {
    return defect_row(segment, kNumUavStates + target);
  }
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

  // Ipopt's user scaling (the scaled variable is scale * z): every entry of z by 1 / the size of
  // its quantity; every defect row of g by 1 / the size of the state it integrates (the defect
  // is a difference of that state); the path rows by 1, as (rho / r)^2 is order one already.
  Eigen::VectorXd variable_scaling(const QuantitySizes& sizes) const;
  Eigen::VectorXd constraint_scaling(const QuantitySizes& sizes) const;

  // Stages of the KKT system (src/kkt/): node j's variables and the defects of segment j - 1,
  // the last node those rows touch. Ordered by stage the KKT matrix is block-tridiagonal, and
  // every leading block is itself a KKT matrix with a full-rank Jacobian (node 0's fixed
  // states leave stage 0 with only its inputs, so segment 0's defects could not go there).
  int num_stages() const { return num_nodes(); }
  int variable_stage(int z_index) const { return z_index / node_size(); }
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
};

}  // namespace iceplan
