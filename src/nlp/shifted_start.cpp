#include "nlp/shifted_start.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "iceplan/dynamics.hpp"
#include "iceplan/simulate.hpp"
#include "iceplan/team.hpp"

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

// UAV `uav`'s model state at node j of z: its N, E, V, psi and the team's U.
Eigen::VectorXd node_state(const Layout& layout, const Eigen::VectorXd& z, int node, int uav) {
  Eigen::VectorXd x(layout.num_states());
  for (int i = 0; i < layout.num_states(); ++i) {
    x[i] = z[i < Layout::kNumUavStates ? layout.uav_state(node, uav, i) : layout.state(node, i)];
  }
  return x;
}

// Every UAV flown from its model state starts[u] with inputs[u] (segments of T, node 0 at
// start_time_s): one UAV by the one rollout, a team as fly_team flies it.
std::vector<Trajectory> fly_from(const ContinuousModel& model,
                                 const std::vector<Eigen::VectorXd>& starts,
                                 const std::vector<Eigen::MatrixXd>& inputs, double T,
                                 double start_time_s) {
  if (starts.size() == 1) {
    return {simulate_inputs(model, starts.front(), inputs.front(), T, kSimulationSubsteps,
                            start_time_s)};
  }
  const Eigen::VectorXd uncertainty = starts.front().tail(starts.front().size() - state::kNumUav);
  const Mesh mesh = Mesh::uniform(static_cast<int>(inputs.front().rows()) - 1, T);
  return fly_team_from(model, starts, uncertainty, inputs, mesh, kSimulationSubsteps, start_time_s);
}

// The states of nodes first_node + 1 .. S of z: each UAV's flight, started at node first_node,
// at its node times.
void set_flown_states(const Layout& layout, const std::vector<Trajectory>& flights, int first_node,
                      Eigen::VectorXd& z) {
  for (int uav = 0; uav < layout.num_uavs(); ++uav) {
    const Trajectory& flight = flights[static_cast<std::size_t>(uav)];
    for (int r = 1; first_node + r < layout.num_nodes(); ++r) {
      layout.set_node_states(first_node + r, flight.states.row(r * kSimulationSubsteps).transpose(),
                             z, uav);
    }
  }
}

// UAV `uav`'s measured model state in `next`: its start and every target's U.
Eigen::VectorXd measured_state(const Scenario& next, int num_targets, int uav) {
  Eigen::VectorXd x = start_state(next, num_targets);
  if (!next.team.empty()) {
    const UavState& s = next.team[static_cast<std::size_t>(uav)].start;
    x.head(state::kNumUav) << s.north_m, s.east_m, s.speed_mps, s.heading_rad;
  }
  return x;
}

}  // namespace

WarmStart shift_plan(const CollocationNlp& nlp, const Solution& previous, int elapsed_nodes,
                     const Scenario& next, const ShiftSettings& settings) {
  const Layout& layout = nlp.layout();
  const int S = layout.num_segments();
  const int e = elapsed_nodes;
  if (next.horizon.segments != S || next.num_modelled_targets() != layout.num_modelled_targets() ||
      next.num_uavs() != layout.num_uavs()) {
    throw std::invalid_argument("shifted_start: scenario of another shape than the Planner's");
  }
  if (previous.num_segments != S || previous.z.size() != layout.num_variables() || e < 0 || e > S) {
    throw std::invalid_argument("shifted_start: previous plan of another shape");
  }
  if (!layout.full()) {  // online plans model every target on every node
    throw std::invalid_argument("shifted_start: a windowed NLP cannot be shifted");
  }
  const int uavs = layout.num_uavs();
  const int node_size = layout.node_size();
  const int segment_rows = layout.segment_rows(0);  // every segment's, in a full layout
  // Node `from`'s block of one z-shaped vector into node `to`'s of another; likewise a
  // segment's block of a g-shaped one.
  const auto copy_node = [&](const Eigen::VectorXd& source, int from, Eigen::VectorXd& target,
                             int to) {
    target.segment(layout.node_begin(to), node_size) =
        source.segment(layout.node_begin(from), node_size);
  };
  const auto copy_segment = [&](const Eigen::VectorXd& source, int from, Eigen::VectorXd& target,
                                int to) {
    target.segment(layout.segment_begin(to), segment_rows) =
        source.segment(layout.segment_begin(from), segment_rows);
  };

  WarmStart warm;
  warm.z.resize(layout.num_variables());
  for (int j = 0; j + e <= S; ++j) copy_node(previous.z, j + e, warm.z, j);

  const ContinuousModel model = planner_model(next);
  const double T = next.horizon.segment_length_s;
  std::vector<Eigen::VectorXd> measured;
  for (int uav = 0; uav < uavs; ++uav) {
    measured.push_back(measured_state(next, layout.num_modelled_targets(), uav));
    for (int j = S - e + 1; j <= S; ++j) {
      warm.z[layout.uav_input(j, uav, Layout::kAccel)] = 0.0;
      warm.z[layout.uav_input(j, uav, Layout::kBank)] = 0.0;
    }
  }
  // Node 0: the measured state, exactly (lower = upper there).
  for (int uav = 0; uav < uavs; ++uav) {
    layout.set_node_states(0, measured[static_cast<std::size_t>(uav)], warm.z, uav);
  }

  if (settings.primal == ShiftGuess::kRollout) {
    std::vector<Eigen::MatrixXd> inputs;
    for (int uav = 0; uav < uavs; ++uav) inputs.push_back(layout.inputs_of(warm.z, uav));
    set_flown_states(layout, fly_from(model, measured, inputs, T, 0.0), 0, warm.z);
  } else {
    if (settings.primal == ShiftGuess::kTranslate) {
      for (int uav = 0; uav < uavs; ++uav) {
        const Eigen::VectorXd& x0 = measured[static_cast<std::size_t>(uav)];
        const double dn = x0[Layout::kNorth] - previous.z[layout.uav_state(e, uav, Layout::kNorth)];
        const double de = x0[Layout::kEast] - previous.z[layout.uav_state(e, uav, Layout::kEast)];
        for (int j = 1; j <= S - e; ++j) {
          warm.z[layout.uav_state(j, uav, Layout::kNorth)] += dn;
          warm.z[layout.uav_state(j, uav, Layout::kEast)] += de;
        }
      }
    }
    // Tail: straight flight from the last shifted node (the new plan's time 0 is now, so node
    // j is at t = j T).
    std::vector<Eigen::VectorXd> last_shifted;
    const std::vector<Eigen::MatrixXd> level(static_cast<std::size_t>(uavs),
                                             Eigen::MatrixXd::Zero(e + 1, Layout::kNumInputs));
    for (int uav = 0; uav < uavs; ++uav)
      last_shifted.push_back(node_state(layout, warm.z, S - e, uav));
    set_flown_states(layout, fly_from(model, last_shifted, level, T, (S - e) * T), S - e, warm.z);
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
  warm.constraint_multipliers = Eigen::VectorXd::Zero(layout.num_constraints());
  warm.lower_bound_multipliers.resize(layout.num_variables());
  warm.upper_bound_multipliers.resize(layout.num_variables());
  for (int s = 0; s < S; ++s) {
    copy_segment(previous.constraint_multipliers, std::min(s + e, S - 1),
                 warm.constraint_multipliers, s);
  }
  // Path rows move with their node or segment, as the defects do.
  const Eigen::VectorXd& before = previous.constraint_multipliers;
  Eigen::VectorXd& after = warm.constraint_multipliers;
  for (int uav = 0; uav < uavs; ++uav) {
    for (int z = 0; z < layout.num_zones(); ++z) {
      for (int j = 1; j <= S; ++j) {
        after[layout.zone_node_row(j, z, uav)] =
            before[layout.zone_node_row(std::min(j + e, S), z, uav)];
      }
      for (int s = 0; s < S; ++s) {
        after[layout.zone_midpoint_row(s, z, uav)] =
            before[layout.zone_midpoint_row(std::min(s + e, S - 1), z, uav)];
      }
    }
    if (layout.has_recovery()) {
      for (int j = 1; j <= S; ++j) {
        after[layout.recovery_row(j, uav)] = before[layout.recovery_row(std::min(j + e, S), uav)];
      }
    }
  }
  for (int pair = 0; pair < layout.num_uav_pairs(); ++pair) {
    for (int j = 1; j <= S; ++j) {
      after[layout.separation_node_row(j, pair)] =
          before[layout.separation_node_row(std::min(j + e, S), pair)];
    }
    for (int s = 0; s < S; ++s) {
      after[layout.separation_midpoint_row(s, pair)] =
          before[layout.separation_midpoint_row(std::min(s + e, S - 1), pair)];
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
