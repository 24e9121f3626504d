// Where everything lives in the decision vector z and the constraint vector g.
//
// z is node-major: z = [x^0, u^0, x^1, u^1, ..., x^S, u^S] with
// x = [N, E, V, psi, U_0 .. U_{K-1}] (n = 4 + K) and u = [a, phi] (m = 2).
// g is segment-major: g = [d^0; ...; d^{S-1}], d^s = [uav rows N, E, V, psi; U_0 .. U_{K-1}].
// This is the only place that does index arithmetic on z and g.
#pragma once

#include <array>

#include "iceplan/dynamics.hpp"

namespace iceplan {

class Layout {
 public:
  static constexpr int kNumUavStates = state::kNumUav;
  static constexpr int kNumInputs = input::kCount;
  // The local tuples the generated kernels take (see src/generated/*.hpp).
  static constexpr int kUavLocals = 2 * (kNumUavStates + kNumInputs);  // [N0..phi0 | N1..phi1]
  static constexpr int kTargetLocals = kUavLocals + 2;                 // ... + [U0 U1]

  // The model's order (iceplan/dynamics.hpp), named here for indexing z.
  static constexpr int kNorth = state::kNorth;
  static constexpr int kEast = state::kEast;
  static constexpr int kSpeed = state::kSpeed;
  static constexpr int kHeading = state::kHeading;
  static constexpr int kAccel = input::kAccel;
  static constexpr int kBank = input::kBank;

  Layout(int num_segments, int num_modelled_targets);

  int num_segments() const { return num_segments_; }
  int num_nodes() const { return num_segments_ + 1; }
  int num_modelled_targets() const { return num_modelled_targets_; }
  int num_states() const { return kNumUavStates + num_modelled_targets_; }  // n
  int node_size() const { return num_states() + kNumInputs; }               // n + m
  int num_variables() const { return num_nodes() * node_size(); }
  int num_constraints() const { return num_segments_ * num_states(); }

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

  // Stages of the KKT system (src/kkt/): node j's variables and the defects of segment j - 1,
  // the last node those rows touch. Ordered by stage the KKT matrix is block-tridiagonal, and
  // every leading block is itself a KKT matrix with a full-rank Jacobian (node 0's fixed
  // states leave stage 0 with only its inputs, so segment 0's defects could not go there).
  int num_stages() const { return num_nodes(); }
  int variable_stage(int z_index) const { return z_index / node_size(); }
  int constraint_stage(int g_row) const { return g_row / num_states() + 1; }

  // z indices of the kernels' local tuples for segment s (nodes s and s+1).
  std::array<int, kUavLocals> uav_locals(int segment) const;
  std::array<int, kTargetLocals> target_locals(int segment, int target) const;

  // z indices of the per-node objective terms' local tuples.
  std::array<int, 2> position_locals(int node) const {
    return {state(node, kNorth), state(node, kEast)};
  }
  std::array<int, 2> input_locals(int node) const {
    return {input(node, kAccel), input(node, kBank)};
  }
  std::array<int, 1> uncertainty_locals(int node, int target) const {
    return {uncertainty(node, target)};
  }

 private:
  int num_segments_;
  int num_modelled_targets_;
};

}  // namespace iceplan
