#include "iceplan/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "iceplan/scenario.hpp"

namespace iceplan {

Mesh Mesh::uniform(int num_segments, double segment_length_s) {
  if (num_segments < 1 || !(segment_length_s > 0.0)) {
    throw std::invalid_argument("Mesh::uniform: expected segments >= 1 and a length > 0");
  }
  Mesh mesh;
  mesh.num_segments_ = num_segments;
  mesh.uniform_length_s_ = segment_length_s;
  return mesh;
}

Mesh Mesh::from_node_times(std::vector<double> node_times_s) {
  if (node_times_s.size() < 2 || node_times_s.front() != 0.0) {
    throw std::invalid_argument("Mesh::from_node_times: expected at least two times, from 0");
  }
  for (std::size_t j = 1; j < node_times_s.size(); ++j) {
    if (!(node_times_s[j] > node_times_s[j - 1]) || !std::isfinite(node_times_s[j])) {
      throw std::invalid_argument("Mesh::from_node_times: time " + std::to_string(j) +
                                  " is not after the one before it");
    }
  }
  Mesh mesh;
  mesh.num_segments_ = static_cast<int>(node_times_s.size()) - 1;
  mesh.node_times_s_ = std::move(node_times_s);
  return mesh;
}

double Mesh::shortest_s() const {
  double shortest = length_s(0);
  for (int s = 1; s < num_segments_; ++s) shortest = std::min(shortest, length_s(s));
  return shortest;
}

double Mesh::longest_s() const {
  double longest = length_s(0);
  for (int s = 1; s < num_segments_; ++s) longest = std::max(longest, length_s(s));
  return longest;
}

int Mesh::segment_at(double t_s) const {
  if (is_uniform()) {
    const double s = std::floor(t_s / uniform_length_s_);
    return static_cast<int>(std::clamp(s, 0.0, static_cast<double>(num_segments_ - 1)));
  }
  const auto after = std::upper_bound(node_times_s_.begin(), node_times_s_.end(), t_s);
  const auto s = static_cast<int>(after - node_times_s_.begin()) - 1;
  return std::clamp(s, 0, num_segments_ - 1);
}

int Mesh::nearest_node(double t_s) const {
  const int s = segment_at(t_s);
  return t_s - time_s(s) <= time_s(s + 1) - t_s ? s : s + 1;
}

double Mesh::node_weight(int node, double reference_length_s) const {
  if (is_uniform()) return uniform_length_s_ / reference_length_s;
  const double before = node > 0 ? length_s(node - 1) : length_s(0);
  const double after = node < num_segments_ ? length_s(node) : length_s(num_segments_ - 1);
  return 0.5 * (before + after) / reference_length_s;
}

Mesh Mesh::split(const std::vector<int>& pieces) const {
  if (static_cast<int>(pieces.size()) != num_segments_) {
    throw std::invalid_argument("Mesh::split: expected one piece count per segment");
  }
  if (std::all_of(pieces.begin(), pieces.end(), [](int n) { return n == 1; })) return *this;
  std::vector<double> times{0.0};
  for (int s = 0; s < num_segments_; ++s) {
    const int n = pieces[static_cast<unsigned>(s)];
    if (n < 1) throw std::invalid_argument("Mesh::split: a segment split into no pieces");
    const double t0 = time_s(s), t1 = time_s(s + 1);
    for (int k = 1; k < n; ++k) times.push_back(t0 + (t1 - t0) * k / n);
    times.push_back(t1);
  }
  return from_node_times(std::move(times));
}

std::vector<double> Mesh::node_times_s() const {
  std::vector<double> times(static_cast<std::size_t>(num_nodes()));
  for (int j = 0; j < num_nodes(); ++j) times[static_cast<unsigned>(j)] = time_s(j);
  return times;
}

Mesh Horizon::node_mesh() const {
  if (refined_node_times_s.empty()) return Mesh::uniform(segments, segment_length_s);
  if (static_cast<int>(refined_node_times_s.size()) != segments + 1) {
    throw std::invalid_argument("Horizon::node_mesh: expected segments + 1 refined node times");
  }
  return Mesh::from_node_times(refined_node_times_s);
}

}  // namespace iceplan
