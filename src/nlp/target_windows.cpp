#include "nlp/target_windows.hpp"

#include <algorithm>
#include <cmath>

#include "iceplan/dynamics.hpp"
#include "route/uncertainty_growth.hpp"

namespace iceplan {
namespace {

// beta of target t at node j of `states`, in the planner's beliefs of its motion.
double beta_at(const TargetMotion& target, const Eigen::MatrixXd& states, int node, double t_s) {
  const double rho = std::hypot(states(node, state::kNorth) - target.north_at(t_s),
                                states(node, state::kEast) - target.east_at(t_s));
  return target.uncertainty.b * std::exp(-target.uncertainty.k * rho);
}

double beta_threshold(const Mesh& mesh) { return kWindowBetaTolerance / mesh.duration_s(); }

TimeSpan padded(double from_s, double to_s, const Mesh& mesh) {
  return {std::max(0.0, from_s - kWindowPadding_s),
          std::min(mesh.duration_s(), to_s + kWindowPadding_s)};
}

TimeSpan merged(const TimeSpan& a, const TimeSpan& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return {std::min(a.from_s, b.from_s), std::max(a.to_s, b.to_s)};
}

// The padded span of the nodes of `states` (those `held` does not hold) where beta of `target`
// exceeds the tolerance; empty when there are none.
TimeSpan near_span(const TargetMotion& target, const Mesh& mesh, const Eigen::MatrixXd& states,
                   const NodeWindow& held) {
  const double threshold = beta_threshold(mesh);
  TimeSpan span;
  for (int j = 0; j < mesh.num_nodes(); ++j) {
    if (held.holds_node(j)) continue;
    if (beta_at(target, states, j, mesh.time_s(j)) > threshold) {
      span = merged(span, padded(mesh.time_s(j), mesh.time_s(j), mesh));
    }
  }
  return span;
}

}  // namespace

double observation_bound(const UncertaintyModel& model, double first_s, double last_s,
                         double top_speed_mps) {
  // int b exp(-k sqrt(d^2 + V^2 t^2)) dt over a straight pass at d = 1/k is 2 K1(1) b / (k V).
  constexpr double kBesselK1AtOne = 0.6019072301972346;
  const double at_start = route::free_uncertainty(model, model.initial, first_s);
  const double left = at_start * std::pow(route::pass_factor(model, top_speed_mps), kBesselK1AtOne);
  return route::free_uncertainty(model, left, last_s - first_s);
}

std::vector<NodeWindow> node_windows(const Scenario& scenario) {
  if (scenario.uncertainty_windows_s.empty()) return {};
  const Mesh mesh = scenario.horizon.node_mesh();
  std::vector<NodeWindow> windows;
  for (const TimeSpan& span : scenario.uncertainty_windows_s) {
    NodeWindow w;
    if (!span.empty()) {
      // The nodes within the span, and one more on each side: the window's ends are nodes.
      w.first = std::max(0, mesh.segment_at(span.from_s));
      w.last = std::min(mesh.num_segments(), mesh.segment_at(span.to_s) + 1);
    }
    windows.push_back(w);
  }
  return windows;
}

std::vector<TimeSpan> spans_from_flight(const Scenario& scenario, const Mesh& mesh,
                                        const Eigen::MatrixXd& states) {
  return spans_from_flights(scenario, mesh, {states});
}

std::vector<TimeSpan> spans_from_flights(const Scenario& scenario, const Mesh& mesh,
                                         const std::vector<Eigen::MatrixXd>& states) {
  const std::vector<TargetMotion> beliefs = planner_targets(scenario);
  std::vector<TimeSpan> spans(static_cast<std::size_t>(scenario.num_modelled_targets()));
  for (std::size_t t = 0; t < spans.size(); ++t) {
    for (const Eigen::MatrixXd& flight : states) {
      spans[t] = merged(spans[t], near_span(beliefs[t], mesh, flight, NodeWindow{}));
    }
  }
  return spans;
}

WindowWidening widen_windows(const Scenario& scenario, const Mesh& mesh,
                             const Eigen::MatrixXd& states) {
  return widen_windows(scenario, mesh, std::vector<Eigen::MatrixXd>{states});
}

WindowWidening widen_windows(const Scenario& scenario, const Mesh& mesh,
                             const std::vector<Eigen::MatrixXd>& states) {
  WindowWidening widening;
  widening.spans = scenario.uncertainty_windows_s;
  if (widening.spans.empty()) return widening;
  const std::vector<NodeWindow> windows = node_windows(scenario);
  const std::vector<TargetMotion> beliefs = planner_targets(scenario);
  for (std::size_t t = 0; t < windows.size(); ++t) {
    TimeSpan outside;
    for (const Eigen::MatrixXd& flight : states) {
      outside = merged(outside, near_span(beliefs[t], mesh, flight, windows[t]));
    }
    if (outside.empty()) continue;
    widening.spans[t] = merged(widening.spans[t], outside);
    widening.targets.push_back(static_cast<int>(t));
  }
  return widening;
}

TargetWindowsRecord windows_record(const Scenario& scenario) {
  const Layout layout(scenario.horizon.segments, scenario.num_modelled_targets(),
                      static_cast<int>(scenario.zones.size()), scenario.recovery.has_value(),
                      node_windows(scenario));
  TargetWindowsRecord record;
  record.spans_s = scenario.uncertainty_windows_s;
  long long modelled = 0;
  for (int j = 0; j < layout.num_nodes(); ++j) {
    const int here = layout.node_states(j) - Layout::kNumUavStates;
    modelled += here;
    record.max_targets_per_node = std::max(record.max_targets_per_node, here);
  }
  record.mean_targets_per_node = static_cast<double>(modelled) / layout.num_nodes();
  return record;
}

Eigen::MatrixXd full_states(const Scenario& scenario, const Layout& layout,
                            const Eigen::VectorXd& z) {
  const Mesh mesh = scenario.horizon.node_mesh();
  const std::vector<TargetMotion> beliefs = planner_targets(scenario);
  Eigen::MatrixXd states(layout.num_nodes(), layout.num_states());
  for (int j = 0; j < layout.num_nodes(); ++j) {
    for (int i = 0; i < Layout::kNumUavStates; ++i) states(j, i) = z[layout.state(j, i)];
  }
  for (int t = 0; t < layout.num_modelled_targets(); ++t) {
    const UncertaintyModel& model = beliefs[static_cast<std::size_t>(t)].uncertainty;
    const NodeWindow& w = layout.window(t);
    const int column = Layout::kNumUavStates + t;
    for (int j = 0; j < layout.num_nodes(); ++j) {
      if (w.holds_node(j)) {
        states(j, column) = z[layout.uncertainty(j, t)];
      } else if (w.empty() || j < w.first) {
        states(j, column) = route::free_uncertainty(model, model.initial, mesh.time_s(j));
      } else {
        states(j, column) = route::free_uncertainty(model, z[layout.uncertainty(w.last, t)],
                                                    mesh.time_s(j) - mesh.time_s(w.last));
      }
    }
  }
  return states;
}

std::vector<Eigen::MatrixXd> uav_full_states(const Scenario& scenario, const Layout& layout,
                                             const Eigen::VectorXd& z) {
  const Eigen::MatrixXd shared = full_states(scenario, layout, z);
  std::vector<Eigen::MatrixXd> states(static_cast<std::size_t>(layout.num_uavs()), shared);
  for (int uav = 1; uav < layout.num_uavs(); ++uav) {
    for (int j = 0; j < layout.num_nodes(); ++j) {
      for (int i = 0; i < Layout::kNumUavStates; ++i) {
        states[static_cast<std::size_t>(uav)](j, i) = z[layout.uav_state(j, uav, i)];
      }
    }
  }
  return states;
}

}  // namespace iceplan
