// The times of a plan's nodes. Uniform: S segments of T, the thesis's grid and the one every
// plan starts on. Refined: mesh refinement (src/nlp/mesh_refinement.*) has split segments where
// the flight needs them shorter, so that segment s runs from time_s(s) to time_s(s + 1).
#pragma once

#include <vector>

namespace iceplan {

class Mesh {
 public:
  Mesh() = default;
  static Mesh uniform(int num_segments, double segment_length_s);
  // Strictly increasing times from 0, at least two (std::invalid_argument otherwise).
  static Mesh from_node_times(std::vector<double> node_times_s);

  int num_segments() const { return num_segments_; }
  int num_nodes() const { return num_segments_ + 1; }
  bool is_uniform() const { return node_times_s_.empty(); }

  // Uniform times are j T and (s + 1/2) T, computed so, as they always were: a uniform plan's
  // parameters are the same to the bit whichever way they are asked for.
  double time_s(int node) const {
    return is_uniform() ? node * uniform_length_s_ : node_times_s_[static_cast<unsigned>(node)];
  }
  double midpoint_s(int segment) const {
    return is_uniform() ? (segment + 0.5) * uniform_length_s_
                        : 0.5 * (time_s(segment) + time_s(segment + 1));
  }
  double length_s(int segment) const {
    return is_uniform() ? uniform_length_s_ : time_s(segment + 1) - time_s(segment);
  }
  double duration_s() const { return time_s(num_segments_); }
  double shortest_s() const;
  double longest_s() const;

  // The segment a time falls in: the last whose start is <= t_s, within 0 .. S - 1.
  int segment_at(double t_s) const;
  // The node nearest a time.
  int nearest_node(double t_s) const;

  // A node's share of the objective's sum over nodes, in units of `reference_length_s`: the
  // mean length of the segments it bounds (the one it bounds, at the ends), so that a sum over
  // a refined mesh approximates the same integral as over the uniform one, and every weight of
  // a uniform mesh of that length is exactly 1.
  double node_weight(int node, double reference_length_s) const;

  // Each segment s split into pieces[s] >= 1 of equal length: the nodes of this mesh are
  // nodes of the result.
  Mesh split(const std::vector<int>& pieces) const;

  std::vector<double> node_times_s() const;

 private:
  int num_segments_ = 0;
  double uniform_length_s_ = 0.0;
  std::vector<double> node_times_s_;  // empty when uniform
};

}  // namespace iceplan
