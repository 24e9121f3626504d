// The hot start of a receding-horizon re-solve (Planner::shifted_start, iceplan/solve.hpp),
// alone: a real solved plan shifted to a measured state that is not where the plan said the UAV
// would be, checked node by node against the contract in the header, and against the NLP's own
// bounds and defects.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "iceplan/dynamics.hpp"
#include "iceplan/simulate.hpp"
#include "iceplan/solve.hpp"
#include "iceplan/team.hpp"

#include "nlp/collocation_nlp.hpp"
#include "nlp/layout.hpp"
#include "support/test_scenarios.hpp"

namespace iceplan {
namespace {

constexpr int kSegments = 10;
constexpr int kElapsed = 3;  // the re-solve starts 3 segments into the previous plan

// Two uncertainty targets, so the uncertainty states are shifted too (K = 2, n = 6).
Scenario previous_scenario() {
  Scenario s = testing::small_scenario(ObjectiveKind::kUncertainty, kSegments, 2);
  s.objective.weights = {100.0, 10.0, 1.0};
  return s;
}

SolveOptions quiet() {
  SolveOptions options;
  options.print_log = false;
  return options;
}

const Solution& previous_plan() {
  static const Solution plan = solve(previous_scenario(), quiet());
  return plan;
}

// The scenario of the re-solve `elapsed` nodes later: the plant is off the plan (a few metres,
// a little faster, a little more to the right, more uncertain than predicted) and one target
// has been heard at a new position, as the MPC loop sets it up.
Scenario next_scenario(const Solution& previous, int elapsed) {
  Scenario next = previous_scenario();
  next.start = {previous.states(elapsed, 0) + 2.5, previous.states(elapsed, 1) - 1.5,
                std::min(previous.states(elapsed, 2) + 0.4, next.bounds.speed_max_mps - 1.0),
                previous.states(elapsed, 3) + 0.03};
  for (int t = 0; t < 2; ++t) {
    next.targets[t].uncertainty.initial = 1.02 * previous.states(elapsed, 4 + t);
  }
  next.targets[0].north_m += 4.0;
  return next;
}

ShiftSettings with_primal(ShiftGuess primal) {
  ShiftSettings settings;
  settings.primal = primal;
  return settings;
}

class ShiftedWarmStart : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(previous_plan().summary.solved) << previous_plan().summary.status;
    ASSERT_GT(previous_plan().constraint_multipliers.size(), 0);
  }
  const Solution& previous = previous_plan();
  const Scenario next = next_scenario(previous_plan(), kElapsed);
  const Planner planner{next, quiet()};
  const Layout layout{kSegments, 2};
  const int n = layout.num_states();
};

// Ipopt reads a bound of magnitude >= 1e19 as none (nlp_lower/upper_bound_inf).
bool bounded_value(double bound) { return std::abs(bound) < 1e19; }

// A shifted value may have been moved inside a bound it sat on: by at most the margin
// (1e-8 relative, bounds of at most 26.8 here), else it is the previous value exactly.
void expect_shifted_value(double shifted, double previous, const std::string& what) {
  if (shifted == previous) return;
  EXPECT_NEAR(shifted, previous, 1e-8 * 26.8) << what;
}

TEST_F(ShiftedWarmStart, NodeZeroIsTheMeasuredStateExactlyForEveryGuess) {
  const Eigen::VectorXd measured = start_state(next, 2);
  for (const ShiftGuess guess : {ShiftGuess::kCopy, ShiftGuess::kTranslate, ShiftGuess::kRollout}) {
    const WarmStart warm = planner.shifted_start(previous, kElapsed, next, with_primal(guess));
    for (int i = 0; i < n; ++i) {
      // Exactly: node 0's states are fixed by lower = upper bounds, uncertainty included (the
      // thesis's hot start left U stale there and the solver crashed on it, 4.11).
      EXPECT_EQ(warm.z[layout.state(0, i)], measured[i]) << "state " << i;
    }
    // Node 0's inputs are the previous plan's inputs at the node now being flown.
    expect_shifted_value(warm.z[layout.input(0, Layout::kAccel)], previous.inputs(kElapsed, 0),
                         "node 0 accel");
    expect_shifted_value(warm.z[layout.input(0, Layout::kBank)], previous.inputs(kElapsed, 1),
                         "node 0 bank");
  }
}

TEST_F(ShiftedWarmStart, ShiftedNodesTakeThePreviousPlansLaterNodes) {
  const WarmStart warm = planner.shifted_start(previous, kElapsed, next);  // kCopy
  for (int j = 1; j <= kSegments - kElapsed; ++j) {
    const std::string node = "node " + std::to_string(j);
    expect_shifted_value(warm.z[layout.input(j, Layout::kAccel)], previous.inputs(j + kElapsed, 0),
                         node + " accel");
    expect_shifted_value(warm.z[layout.input(j, Layout::kBank)], previous.inputs(j + kElapsed, 1),
                         node + " bank");
    // kCopy: the states as they were too (only speed is bounded, so only it may move).
    for (int i = 0; i < n; ++i) {
      if (i == Layout::kSpeed) {
        expect_shifted_value(warm.z[layout.state(j, i)], previous.states(j + kElapsed, i),
                             node + " speed");
      } else {
        EXPECT_EQ(warm.z[layout.state(j, i)], previous.states(j + kElapsed, i))
            << node << " state " << i;
      }
    }
  }
}

TEST_F(ShiftedWarmStart, TailIsStraightLevelFlightFromTheLastShiftedNode) {
  const WarmStart warm = planner.shifted_start(previous, kElapsed, next);
  const int last = kSegments - kElapsed;  // the last shifted node: the previous plan's node S
  const double T = next.horizon.segment_length_s;
  const ContinuousModel model = planner_model(next);
  // Straight and level in still air from the previous plan's last node: speed and heading
  // held, T * V further along the heading per node.
  const double v = previous.states(kSegments, Layout::kSpeed);
  const double psi = previous.states(kSegments, Layout::kHeading);
  Eigen::VectorXd x = previous.states.row(kSegments).transpose();
  for (int j = last + 1; j <= kSegments; ++j) {
    const std::string node = "node " + std::to_string(j);
    EXPECT_EQ(warm.z[layout.input(j, Layout::kAccel)], 0.0) << node;
    EXPECT_EQ(warm.z[layout.input(j, Layout::kBank)], 0.0) << node;
    const double flown_m = (j - last) * T * v;
    expect_shifted_value(warm.z[layout.state(j, Layout::kSpeed)], v, node + " speed");
    EXPECT_NEAR(warm.z[layout.state(j, Layout::kHeading)], psi, 1e-12) << node;
    EXPECT_NEAR(warm.z[layout.state(j, Layout::kNorth)],
                previous.states(kSegments, Layout::kNorth) + flown_m * std::cos(psi), 1e-9)
        << node;
    EXPECT_NEAR(warm.z[layout.state(j, Layout::kEast)],
                previous.states(kSegments, Layout::kEast) + flown_m * std::sin(psi), 1e-9)
        << node;
    // The uncertainty states along the straight line: RK4 at T/10 in the planner's model.
    for (int k = 0; k < kSimulationSubsteps; ++k) {
      const double h = T / kSimulationSubsteps;
      x = rk4_step(model, (j - 1) * T + k * h, h, x, Input{}, Input{});
    }
    for (int t = 0; t < 2; ++t) {
      EXPECT_NEAR(warm.z[layout.uncertainty(j, t)], x[4 + t], 1e-9 * std::abs(x[4 + t]))
          << node << " U_" << t;
    }
  }
}

TEST_F(ShiftedWarmStart, ElapsedWholeHorizonIsStraightFlightFromTheMeasuredState) {
  const WarmStart warm = planner.shifted_start(previous, kSegments, next);
  const Eigen::VectorXd measured = start_state(next, 2);
  for (int j = 1; j <= kSegments; ++j) {
    EXPECT_EQ(warm.z[layout.input(j, Layout::kAccel)], 0.0);
    EXPECT_EQ(warm.z[layout.input(j, Layout::kBank)], 0.0);
    const double flown_m = j * next.horizon.segment_length_s * measured[Layout::kSpeed];
    EXPECT_NEAR(warm.z[layout.state(j, Layout::kNorth)],
                measured[0] + flown_m * std::cos(measured[Layout::kHeading]), 1e-9);
    EXPECT_NEAR(warm.z[layout.state(j, Layout::kEast)],
                measured[1] + flown_m * std::sin(measured[Layout::kHeading]), 1e-9);
  }
}

// Ipopt pushes any starting value that is on or outside a bound, which undoes a warm start;
// so every bounded value of the guess is strictly inside, node 0 (fixed) exactly on it. The
// previous plan is edited to sit on and beyond bounds, so the clamp has work to do.
TEST_F(ShiftedWarmStart, EveryBoundedValueIsStrictlyInsideItsBounds) {
  Solution edited = previous;
  const UavBounds& b = next.bounds;
  edited.z[layout.input(kElapsed + 1, Layout::kAccel)] = b.accel_max_mps2;
  edited.z[layout.input(kElapsed + 2, Layout::kAccel)] = b.accel_min_mps2 - 0.5;
  edited.z[layout.input(kElapsed + 3, Layout::kBank)] = b.bank_min_rad;
  edited.z[layout.input(kElapsed + 4, Layout::kBank)] = b.bank_max_rad + 0.1;
  edited.z[layout.state(kElapsed + 1, Layout::kSpeed)] = b.speed_min_mps;
  edited.z[layout.state(kElapsed + 2, Layout::kSpeed)] = b.speed_max_mps + 1.0;
  const CollocationNlp nlp(next);
  const Eigen::VectorXd& lower = nlp.lower_bounds();
  const Eigen::VectorXd& upper = nlp.upper_bounds();
  for (const double margin : {1e-8, 1e-3}) {
    for (const ShiftGuess guess :
         {ShiftGuess::kCopy, ShiftGuess::kTranslate, ShiftGuess::kRollout}) {
      ShiftSettings settings = with_primal(guess);
      settings.interior_margin = margin;
      const WarmStart warm = planner.shifted_start(edited, kElapsed, next, settings);
      ASSERT_EQ(warm.z.size(), lower.size());
      // The distance to a bound is computed by a subtraction next to it, which loses up to
      // ~1e-8 of a 1e-8 margin (2 ulp of 3 against 3e-8): 1e-6 of the margin is rounding.
      const double rounding = 1.0 - 1e-6;
      int bounded = 0;
      for (Eigen::Index i = 0; i < warm.z.size(); ++i) {
        if (lower[i] == upper[i]) {
          EXPECT_EQ(warm.z[i], lower[i]) << "fixed z[" << i << "]";
          continue;
        }
        if (bounded_value(lower[i])) {
          ++bounded;
          EXPECT_GE(warm.z[i] - lower[i], margin * std::max(1.0, std::abs(lower[i])) * rounding)
              << "z[" << i << "] margin " << margin;
        }
        if (bounded_value(upper[i])) {
          EXPECT_GE(upper[i] - warm.z[i], margin * std::max(1.0, std::abs(upper[i])) * rounding)
              << "z[" << i << "] margin " << margin;
        }
      }
      // Speed, accel and bank at every node but node 0's speed; U >= 0 of both targets at every
      // node but node 0.
      EXPECT_EQ(bounded, 3 * (kSegments + 1) - 1 + 2 * kSegments);
    }
  }
}

TEST_F(ShiftedWarmStart, MultipliersAreShiftedByTheElapsedNodes) {
  const WarmStart warm = planner.shifted_start(previous, kElapsed, next);
  ASSERT_EQ(warm.constraint_multipliers.size(), layout.num_constraints());
  ASSERT_EQ(warm.lower_bound_multipliers.size(), layout.num_variables());
  ASSERT_EQ(warm.upper_bound_multipliers.size(), layout.num_variables());
  // Segment s takes segment s + e; the tail repeats the last segment's.
  for (int s = 0; s < kSegments; ++s) {
    const int from = std::min(s + kElapsed, kSegments - 1);
    for (int i = 0; i < n; ++i) {
      EXPECT_EQ(warm.constraint_multipliers[layout.defect_row(s, i)],
                previous.constraint_multipliers[layout.defect_row(from, i)])
          << "segment " << s << " row " << i;
    }
  }
  // Node j takes node j + e; the tail repeats the last node's.
  for (int j = 0; j <= kSegments; ++j) {
    const int from = std::min(j + kElapsed, kSegments);
    for (int i = 0; i < layout.node_size(); ++i) {
      const int to_index = j * layout.node_size() + i;
      const int from_index = from * layout.node_size() + i;
      EXPECT_EQ(warm.lower_bound_multipliers[to_index],
                previous.lower_bound_multipliers[from_index])
          << "node " << j << " entry " << i;
      EXPECT_EQ(warm.upper_bound_multipliers[to_index],
                previous.upper_bound_multipliers[from_index])
          << "node " << j << " entry " << i;
    }
  }
}

TEST_F(ShiftedWarmStart, MultipliersOffOrMissingGivePrimalOnlyWarmStart) {
  ShiftSettings off;
  off.multipliers = false;
  const WarmStart primal_only = planner.shifted_start(previous, kElapsed, next, off);
  EXPECT_EQ(primal_only.z.size(), layout.num_variables());
  EXPECT_EQ(primal_only.constraint_multipliers.size(), 0);
  EXPECT_EQ(primal_only.lower_bound_multipliers.size(), 0);
  EXPECT_EQ(primal_only.upper_bound_multipliers.size(), 0);
  // A previous solution without multipliers (a failed solve has none) cannot shift them.
  Solution bare = previous;
  bare.constraint_multipliers.resize(0);
  const WarmStart from_bare = planner.shifted_start(bare, kElapsed, next);
  EXPECT_EQ(from_bare.constraint_multipliers.size(), 0);
  EXPECT_EQ(from_bare.z, planner.shifted_start(previous, kElapsed, next).z);
}

TEST_F(ShiftedWarmStart, TranslateMovesNorthEastByTheNodeZeroOffset) {
  const WarmStart copy = planner.shifted_start(previous, kElapsed, next);
  const WarmStart moved =
      planner.shifted_start(previous, kElapsed, next, with_primal(ShiftGuess::kTranslate));
  const double dn = next.start.north_m - previous.states(kElapsed, 0);
  const double de = next.start.east_m - previous.states(kElapsed, 1);
  ASSERT_GT(std::hypot(dn, de), 1.0);  // the plant really is off the plan
  for (int j = 1; j <= kSegments - kElapsed; ++j) {
    EXPECT_DOUBLE_EQ(moved.z[layout.state(j, Layout::kNorth)],
                     previous.states(j + kElapsed, 0) + dn)
        << j;
    EXPECT_DOUBLE_EQ(moved.z[layout.state(j, Layout::kEast)], previous.states(j + kElapsed, 1) + de)
        << j;
    // Nothing else moves: speed, heading, uncertainty and the inputs are kCopy's.
    for (int i = Layout::kSpeed; i < layout.node_size(); ++i) {
      const int index = layout.node_begin(j) + i;
      EXPECT_EQ(moved.z[index], copy.z[index]) << j << ", " << i;
    }
  }
  // The UAV kinematics are translation-invariant, so the defects of the segments between
  // shifted nodes stay as solved (not those of segment 0, which ends at the measured state,
  // nor the uncertainty rows, which see the targets from the moved positions).
  const CollocationNlp nlp(next);
  Eigen::VectorXd g(layout.num_constraints());
  ASSERT_TRUE(nlp.constraints(moved.z.data(), g.data()));
  for (int s = 1; s < kSegments - kElapsed; ++s) {
    for (int i = 0; i < Layout::kNumUavStates; ++i) {
      EXPECT_LT(std::abs(g[layout.defect_row(s, i)]), 1e-6) << "segment " << s << " row " << i;
    }
  }
}

// The rollout flies the shifted inputs from the measured state with RK4, so every defect is only
// what Hermite-Simpson leaves on an RK4 flight: centimetres in the UAV rows (as a solved plan's
// RK4 deviation), a few per cent of U in the uncertainty rows, whose rate is stiff against a 1 s
// segment (U falls from 270 to 20 in 10 s here). kCopy instead leaves metres at its two seams:
// segment 0 (the measured state against the previous plan's node e + 1) and segment S - e (the
// last shifted node, flown with its own inputs, against a tail flown with zero inputs).
TEST_F(ShiftedWarmStart, RolloutHasNearZeroDefectsEverywhere) {
  const CollocationNlp nlp(next);
  Eigen::VectorXd copy_g(layout.num_constraints());
  const WarmStart copy = planner.shifted_start(previous, kElapsed, next);
  ASSERT_TRUE(nlp.constraints(copy.z.data(), copy_g.data()));
  const WarmStart rollout =
      planner.shifted_start(previous, kElapsed, next, with_primal(ShiftGuess::kRollout));
  Eigen::VectorXd g(layout.num_constraints());
  ASSERT_TRUE(nlp.constraints(rollout.z.data(), g.data()));
  for (int s = 0; s < kSegments; ++s) {
    for (int i = 0; i < Layout::kNumUavStates; ++i) {
      EXPECT_LT(std::abs(g[layout.defect_row(s, i)]), 0.05) << "segment " << s << " row " << i;
    }
    for (int t = 0; t < 2; ++t) {
      const double u = std::max(std::abs(rollout.z[layout.uncertainty(s, t)]),
                                std::abs(rollout.z[layout.uncertainty(s + 1, t)]));
      EXPECT_LT(std::abs(g[layout.target_row(s, t)]), 0.1 * std::max(1.0, u))
          << "segment " << s << " target " << t;
    }
  }
  for (const int seam : {0, kSegments - kElapsed}) {
    double copy_uav = 0.0;
    for (int i = 0; i < Layout::kNumUavStates; ++i) {
      copy_uav = std::max(copy_uav, std::abs(copy_g[layout.defect_row(seam, i)]));
    }
    EXPECT_GT(copy_uav, 0.1) << "kCopy's seam at segment " << seam;
  }
  // And the rollout is simulate_inputs's flight of the guess's own inputs, node by node. The
  // inputs were flown before they were clamped inside their bounds (by <= 3e-8 here, the plan
  // sits on its accel and bank bounds), which moves the flight by ~1e-6 over 10 s: 1e-5.
  Eigen::MatrixXd inputs(kSegments + 1, 2);
  for (int j = 0; j <= kSegments; ++j) {
    inputs(j, 0) = rollout.z[layout.input(j, Layout::kAccel)];
    inputs(j, 1) = rollout.z[layout.input(j, Layout::kBank)];
  }
  const Trajectory flown = simulate_inputs(planner_model(next), start_state(next, 2), inputs,
                                           next.horizon.segment_length_s);
  for (int j = 1; j <= kSegments; ++j) {
    for (int i = 0; i < n; ++i) {
      if (i == Layout::kSpeed) continue;  // may have been clamped inside its bounds
      EXPECT_NEAR(rollout.z[layout.state(j, i)], flown.states(j * kSimulationSubsteps, i),
                  1e-5 * std::max(1.0, std::abs(flown.states(j * kSimulationSubsteps, i))))
          << "node " << j << " state " << i;
    }
  }
}

// A team's hot start: every UAV at its measured state at node 0, its own later nodes and inputs
// shifted, and the rollout the team's flight (fly_team) of the guess's inputs, so that every
// defect, the shared uncertainty's included, is near zero.
TEST(ShiftedTeamStart, EveryUavStartsWhereItIsAndTheRolloutIsTheTeamsFlight) {
  const Scenario previous_team = testing::with_team(previous_scenario(), 2, 20.0);
  const Solution plan = solve(previous_team, quiet());
  ASSERT_TRUE(plan.summary.solved) << plan.summary.status;
  ASSERT_EQ(plan.team.size(), 2u);
  Scenario next = previous_team;
  for (std::size_t uav = 0; uav < 2; ++uav) {
    const Eigen::MatrixXd& x = plan.team[uav].states;
    next.team[uav].start = {x(kElapsed, 0) + (uav == 0 ? 2.0 : -1.0), x(kElapsed, 1) - 1.0,
                            x(kElapsed, 2), x(kElapsed, 3) + 0.02};
  }
  next.start = next.team[0].start;
  for (int t = 0; t < 2; ++t) {
    next.targets[t].uncertainty.initial = 1.02 * plan.states(kElapsed, 4 + t);
  }
  const Planner planner(next, quiet());
  const Layout& layout = planner.layout();
  const WarmStart copy = planner.shifted_start(plan, kElapsed, next);
  const WarmStart rollout =
      planner.shifted_start(plan, kElapsed, next, with_primal(ShiftGuess::kRollout));
  for (int uav = 0; uav < 2; ++uav) {
    const UavState& at = next.team[static_cast<std::size_t>(uav)].start;
    for (const WarmStart* warm : {&copy, &rollout}) {
      EXPECT_EQ(warm->z[layout.uav_state(0, uav, Layout::kNorth)], at.north_m);
      EXPECT_EQ(warm->z[layout.uav_state(0, uav, Layout::kHeading)], at.heading_rad);
    }
    // kCopy: node j is the previous plan's node j + e, inputs included.
    const Eigen::MatrixXd& x = plan.team[static_cast<std::size_t>(uav)].states;
    const Eigen::MatrixXd& u = plan.team[static_cast<std::size_t>(uav)].inputs;
    for (int j = 1; j + kElapsed <= kSegments; ++j) {
      EXPECT_NEAR(copy.z[layout.uav_state(j, uav, Layout::kEast)], x(j + kElapsed, 1), 1e-6);
      EXPECT_NEAR(copy.z[layout.uav_input(j, uav, Layout::kBank)], u(j + kElapsed, 1), 1e-6);
    }
    EXPECT_EQ(copy.z[layout.uav_input(kSegments, uav, Layout::kBank)], 0.0);  // the tail's
  }
  const CollocationNlp nlp(next);
  Eigen::VectorXd g(layout.num_constraints());
  ASSERT_TRUE(nlp.constraints(rollout.z.data(), g.data()));
  for (int s = 0; s < kSegments; ++s) {
    for (int uav = 0; uav < 2; ++uav) {
      for (int i = 0; i < Layout::kNumUavStates; ++i) {
                // Hermite-Simpson against RK4 on a 1 s segment: centimetres, as for one UAV.
        EXPECT_LT(std::abs(g[layout.uav_rows(s, uav) + i]), 0.1)
            << "segment " << s << " UAV " << uav << " row " << i;
      }
    }
    for (int t = 0; t < 2; ++t) {
      const double level = std::max(std::abs(rollout.z[layout.uncertainty(s, t)]),
                                    std::abs(rollout.z[layout.uncertainty(s + 1, t)]));
      EXPECT_LT(std::abs(g[layout.target_row(s, t)]), 0.1 * std::max(1.0, level))
          << "segment " << s << " target " << t;
    }
  }
  // The separation and zone multipliers move with their nodes as the defects' do.
  ASSERT_EQ(copy.constraint_multipliers.size(), layout.num_constraints());
  for (int j = 1; j + kElapsed <= kSegments; ++j) {
    EXPECT_EQ(copy.constraint_multipliers[layout.separation_node_row(j, 0)],
              plan.constraint_multipliers[layout.separation_node_row(j + kElapsed, 0)]);
  }
}

TEST_F(ShiftedWarmStart, PreviousPlanOfAnotherShapeOrElapsedOutOfRangeThrows) {
  EXPECT_THROW(planner.shifted_start(previous, -1, next), std::invalid_argument);
  EXPECT_THROW(planner.shifted_start(previous, kSegments + 1, next), std::invalid_argument);
  Scenario longer = next;
  longer.horizon.segments = kSegments + 2;
  EXPECT_THROW(planner.shifted_start(previous, kElapsed, longer), std::invalid_argument);
  Scenario fewer_targets = next;
  fewer_targets.targets.pop_back();
  EXPECT_THROW(planner.shifted_start(previous, kElapsed, fewer_targets), std::invalid_argument);
}

}  // namespace
}  // namespace iceplan
