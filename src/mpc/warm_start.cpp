#include "mpc/warm_start.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "iceplan/dynamics.hpp"
#include "iceplan/simulate.hpp"
#include "nlp/layout.hpp"

namespace iceplan {
namespace {

// Puts v strictly inside [lower, upper]: at least margin * max(1, |bound|) from each bound, but
// never past the middle of the range.
double clamp_inside(double v, double lower, double upper, double margin) {
  const double half = 0.5 * (upper - lower);
  const double lo = lower + std::min(margin * std::max(1.0, std::abs(lower)), 0.5 * half);
  const double hi = upper - std::min(margin * std::max(1.0, std::abs(upper)), 0.5 * half);
  return std::clamp(v, lo, hi);
}

}  // namespace

WarmStart shifted_warm_start(const Solution& previous, int elapsed_nodes, const Scenario& next,
                             const ShiftSettings& settings) {
  const Layout layout(next.horizon.segments, next.num_modelled_targets());
  const int S = layout.num_segments();
  const int e = elapsed_nodes;
  if (previous.num_segments != S || previous.z.size() != layout.num_variables() || e < 0 || e > S) {
    throw std::invalid_argument("shifted_warm_start: previous plan of another shape");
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
    const Trajectory flown = simulate_inputs(model, x0, inputs, T);
    for (int j = 1; j <= S; ++j) {
      warm.z.segment(layout.state(j, 0), n) = flown.states.row(j * kSimulationSubsteps).transpose();
    }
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
    const Trajectory tail = simulate_inputs(model, warm.z.segment(layout.state(S - e, 0), n), level,
                                            T, kSimulationSubsteps, (S - e) * T);
    for (int r = 1; r <= e; ++r) {
      warm.z.segment(layout.state(S - e + r, 0), n) =
          tail.states.row(r * kSimulationSubsteps).transpose();
    }
  }

  const UavBounds& b = next.bounds;
  const double m = settings.interior_margin;
  for (int j = 0; j <= S; ++j) {
    if (j > 0) {
      double& v = warm.z[layout.state(j, Layout::kSpeed)];
      v = clamp_inside(v, b.speed_min_mps, b.speed_max_mps, m);
    }
    double& a = warm.z[layout.input(j, Layout::kAccel)];
    a = clamp_inside(a, b.accel_min_mps2, b.accel_max_mps2, m);
    double& phi = warm.z[layout.input(j, Layout::kBank)];
    phi = clamp_inside(phi, b.bank_min_rad, b.bank_max_rad, m);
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
  for (int j = 0; j <= S; ++j) {
    copy_node(previous.lower_bound_multipliers, std::min(j + e, S), warm.lower_bound_multipliers,
              j);
    copy_node(previous.upper_bound_multipliers, std::min(j + e, S), warm.upper_bound_multipliers,
              j);
  }
  return warm;
}

}  // namespace iceplan
