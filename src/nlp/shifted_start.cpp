#include "nlp/shifted_start.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "iceplan/dynamics.hpp"
#include "iceplan/simulate.hpp"

namespace iceplan {
namespace {

// Puts v strictly inside [lower, upper]: at least margin * max(1, |bound|) from each bound, but
// never past the middle of the range. A fixed value (lower = upper) goes to its bound; an absent
// bound (+-2e19) moves nothing.
double clamp_inside(double v, double lower, double upper, double margin) {
  const double half = 0.5 * (upper - lower);
  const double lo = lower + std::min(margin * std::max(1.0, std::abs(lower)), 0.5 * half);
  const double hi = upper - std::min(margin * std::max(1.0, std::abs(upper)), 0.5 * half);
  return std::clamp(v, lo, hi);
}

// The states of nodes first_node + 1 .. S of z: a flight's, started at node first_node, at its
// node times.
void set_flown_states(const Layout& layout, const Trajectory& flight, int first_node,
                      Eigen::VectorXd& z) {
  for (int r = 1; first_node + r < layout.num_nodes(); ++r) {
    z.segment(layout.state(first_node + r, 0), layout.num_states()) =
        flight.states.row(r * kSimulationSubsteps).transpose();
  }
}

}  // namespace

WarmStart shift_plan(const CollocationNlp& nlp, const Solution& previous, int elapsed_nodes,
                     const Scenario& next, const ShiftSettings& settings) {
  const Layout& layout = nlp.layout();
  const int S = layout.num_segments();
  const int e = elapsed_nodes;
  if (next.horizon.segments != S || next.num_modelled_targets() != layout.num_modelled_targets()) {
    throw std::invalid_argument("shifted_start: scenario of another shape than the Planner's");
  }
  if (previous.num_segments != S || previous.z.size() != layout.num_variables() || e < 0 || e > S) {
    throw std::invalid_argument("shifted_start: previous plan of another shape");
  }
  if (!layout.full()) {  // online plans model every target on every node
    throw std::invalid_argument("shifted_start: a windowed NLP cannot be shifted");
  }
  const int n = layout.num_states();
  const int node_size = layout.node_size();
  // Node `from`'s block of one z-shaped vector into node `to`'s of another; likewise a
  // segment's block of a g-shaped one.
  const auto copy_node = [&](const Eigen::VectorXd& source, int from, Eigen::VectorXd& target,
                             int to) {
    target.segment(layout.node_begin(to), node_size) =
        source.segment(layout.node_begin(from), node_size);
  };
  const auto copy_segment = [&](const Eigen::VectorXd& source, int from, Eigen::VectorXd& target,
                                int to) {
    target.segment(layout.segment_begin(to), n) = source.segment(layout.segment_begin(from), n);
  };

  WarmStart warm;
  warm.z.resize(layout.num_variables());
  for (int j = 0; j + e <= S; ++j) copy_node(previous.z, j + e, warm.z, j);

  const ContinuousModel model = planner_model(next);
  const double T = next.horizon.segment_length_s;
  const Eigen::VectorXd x0 = start_state(next, layout.num_modelled_targets());
  for (int j = S - e + 1; j <= S; ++j) {
    warm.z[layout.input(j, Layout::kAccel)] = 0.0;
    warm.z[layout.input(j, Layout::kBank)] = 0.0;
  }
  // Node 0: the measured state, exactly (lower = upper there).
  warm.z.segment(layout.state(0, 0), n) = x0;

  if (settings.primal == ShiftGuess::kRollout) {
    Eigen::MatrixXd inputs(S + 1, Layout::kNumInputs);
    for (int j = 0; j <= S; ++j) {
      inputs(j, 0) = warm.z[layout.input(j, Layout::kAccel)];
      inputs(j, 1) = warm.z[layout.input(j, Layout::kBank)];
    }
    set_flown_states(layout, simulate_inputs(model, x0, inputs, T), 0, warm.z);
  } else {
    if (settings.primal == ShiftGuess::kTranslate) {
      const double dn = x0[Layout::kNorth] - previous.z[layout.state(e, Layout::kNorth)];
      const double de = x0[Layout::kEast] - previous.z[layout.state(e, Layout::kEast)];
      for (int j = 1; j <= S - e; ++j) {
        warm.z[layout.state(j, Layout::kNorth)] += dn;
        warm.z[layout.state(j, Layout::kEast)] += de;
      }
    }
    // Tail: straight flight from the last shifted node (the new plan's time 0 is now, so node
    // j is at t = j T).
    const Eigen::MatrixXd level = Eigen::MatrixXd::Zero(e + 1, Layout::kNumInputs);
    set_flown_states(layout,
                     simulate_inputs(model, warm.z.segment(layout.state(S - e, 0), n), level, T,
                                     kSimulationSubsteps, (S - e) * T),
                     S - e, warm.z);
  }

  Eigen::VectorXd lower, upper;
  nlp.variable_bounds(next, lower, upper, &warm.z);
  for (Eigen::Index i = 0; i < warm.z.size(); ++i) {
    warm.z[i] = clamp_inside(warm.z[i], lower[i], upper[i], settings.interior_margin);
  }

  if (!settings.multipliers || previous.constraint_multipliers.size() != layout.num_constraints() ||
      previous.lower_bound_multipliers.size() != layout.num_variables() ||
      previous.upper_bound_multipliers.size() != layout.num_variables()) {
    return warm;
  }
  warm.constraint_multipliers.resize(layout.num_constraints());
  warm.lower_bound_multipliers.resize(layout.num_variables());
  warm.upper_bound_multipliers.resize(layout.num_variables());
  for (int s = 0; s < S; ++s) {
    copy_segment(previous.constraint_multipliers, std::min(s + e, S - 1),
                 warm.constraint_multipliers, s);
  }
  // Path rows move with their node or segment, as the defects do.
  const Eigen::VectorXd& before = previous.constraint_multipliers;
  Eigen::VectorXd& after = warm.constraint_multipliers;
  for (int z = 0; z < layout.num_zones(); ++z) {
    for (int j = 1; j <= S; ++j) {
      after[layout.zone_node_row(j, z)] = before[layout.zone_node_row(std::min(j + e, S), z)];
    }
    for (int s = 0; s < S; ++s) {
      after[layout.zone_midpoint_row(s, z)] =
          before[layout.zone_midpoint_row(std::min(s + e, S - 1), z)];
    }
  }
  if (layout.has_recovery()) {
    for (int j = 1; j <= S; ++j) {
      after[layout.recovery_row(j)] = before[layout.recovery_row(std::min(j + e, S))];
    }
  }
  for (int j = 0; j <= S; ++j) {
    copy_node(previous.lower_bound_multipliers, std::min(j + e, S), warm.lower_bound_multipliers,
              j);
    copy_node(previous.upper_bound_multipliers, std::min(j + e, S), warm.upper_bound_multipliers,
              j);
  }
  return warm;
}

}  // namespace iceplan
