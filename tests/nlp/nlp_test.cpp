// The assembled NLP: constraint Jacobian and Lagrangian Hessian against finite differences
// of the assembled g and of the Lagrangian's gradient, for K = 0, 1 and 4 uncertainty
// states, plus the structure Ipopt is given (lower triangle, no duplicates, block layout).
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <string>
#include <utility>

#include "nlp/blocks.hpp"
#include "nlp/collocation_nlp.hpp"
#include "nlp/initial_guess.hpp"
#include "support/finite_difference.hpp"
#include "support/test_scenarios.hpp"

namespace iceplan {
namespace {

using testing::central_jacobian;
using testing::close;

constexpr double kTolerance = 1e-6;  // as the kernel tests: central differences, relative

struct Instance {
  ObjectiveKind kind;
  int num_targets;
  bool refined = false;   // segments of 0.4, 1.1 and 1.5 s (horizon.mesh: refined's node times)
  bool windowed = false;  // target 0 on nodes 1 .. 3, target 1 on 0 .. 2 (solver.target_windows)
  int num_uavs = 1;       // a team (uavs:) with separation rows for every pair
};

class AssembledNlpTest : public ::testing::TestWithParam<Instance> {
 protected:
  // Wind and target drift in the planner's model: the kernels see them as parameters. Zones
  // (static and moving) and the recovery add every path row.
  static Scenario drifting_in_wind(const Instance& instance) {
    Scenario s =
        testing::with_zones(testing::small_scenario(instance.kind, 3, instance.num_targets));
    s.wind = {-3.0, 1.0};
    s.planner.wind_known = true;
    s.planner.targets_constant_velocity = true;
    for (Target& t : s.targets) t.drift_north_mps = 1.2, t.drift_east_mps = -0.8;
    if (instance.refined) s.horizon.refined_node_times_s = {0.0, 0.4, 1.5, 3.0};
    if (instance.windowed) s.uncertainty_windows_s = {{1.2, 3.0}, {0.0, 1.5}};
    if (instance.num_uavs > 1) s = testing::with_team(s, instance.num_uavs, 45.0);
    return s;
  }

  // A point near the straight-flight guess, with non-zero inputs so every term is active.
  static Eigen::VectorXd perturbed_point(const Scenario& s, const CollocationNlp& nlp) {
    Eigen::VectorXd z = straight_flight_guess(s, nlp.layout());
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const Layout& l = nlp.layout();
    for (int j = 0; j < l.num_nodes(); ++j) {
      for (int uav = 0; uav < l.num_uavs(); ++uav) {
        z[l.uav_state(j, uav, Layout::kNorth)] += 5 * unit(rng);
        z[l.uav_state(j, uav, Layout::kEast)] += 5 * unit(rng);
        z[l.uav_state(j, uav, Layout::kSpeed)] += 2 * unit(rng);
        z[l.uav_state(j, uav, Layout::kHeading)] += 0.3 * unit(rng);
        z[l.uav_input(j, uav, Layout::kAccel)] = 2 * unit(rng);
        z[l.uav_input(j, uav, Layout::kBank)] = 0.4 * unit(rng);
      }
      for (int t = 0; t < l.num_modelled_targets(); ++t) {
        if (l.uncertainty(j, t) >= 0) z[l.uncertainty(j, t)] += 10 * unit(rng);
      }
    }
    return z;
  }
};

TEST_P(AssembledNlpTest, JacobianMatchesFiniteDifferencesOfG) {
  const Scenario s = drifting_in_wind(GetParam());
  const CollocationNlp nlp(s);
  const Layout& l = nlp.layout();
  const Eigen::VectorXd z = perturbed_point(s, nlp);
  std::vector<double> z_vec(z.data(), z.data() + z.size());
  const auto fd = central_jacobian([&](const double* x, double* g) { nlp.constraints(x, g); },
                                   z_vec, l.num_constraints());
  std::vector<double> values(nlp.sparsity().jacobian_rows.size());
  ASSERT_TRUE(nlp.jacobian_values(z.data(), values.data()));
  std::vector<std::vector<double>> dense(l.num_constraints(),
                                         std::vector<double>(l.num_variables(), 0.0));
  for (std::size_t k = 0; k < values.size(); ++k) {
    dense[nlp.sparsity().jacobian_rows[k]][nlp.sparsity().jacobian_cols[k]] += values[k];
  }
  for (int r = 0; r < l.num_constraints(); ++r) {
    for (int c = 0; c < l.num_variables(); ++c) {
      EXPECT_TRUE(close(dense[r][c], fd[r][c], kTolerance))
          << "dg[" << r << "]/dz[" << c << "]: assembled " << dense[r][c] << ", FD " << fd[r][c];
    }
  }
}

TEST_P(AssembledNlpTest, HessianMatchesFiniteDifferencesOfLagrangianGradient) {
  const Scenario s = drifting_in_wind(GetParam());
  const CollocationNlp nlp(s);
  const Layout& l = nlp.layout();
  const Eigen::VectorXd z = perturbed_point(s, nlp);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<double> lambda(l.num_constraints());
  for (double& v : lambda) v = unit(rng);
  const double objective_factor = 0.7;

  const auto& jr = nlp.sparsity().jacobian_rows;
  const auto& jc = nlp.sparsity().jacobian_cols;
  auto lagrangian_gradient = [&](const double* x, double* grad) {
    nlp.objective_gradient(x, grad);
    for (int i = 0; i < l.num_variables(); ++i) grad[i] *= objective_factor;
    std::vector<double> jac(jr.size());
    nlp.jacobian_values(x, jac.data());
    for (std::size_t k = 0; k < jac.size(); ++k) grad[jc[k]] += lambda[jr[k]] * jac[k];
  };
  std::vector<double> z_vec(z.data(), z.data() + z.size());
  const auto fd = central_jacobian(lagrangian_gradient, z_vec, l.num_variables());

  std::vector<double> values(nlp.sparsity().hessian_rows.size());
  ASSERT_TRUE(nlp.hessian_values(z.data(), objective_factor, lambda.data(), values.data()));
  std::vector<std::vector<double>> dense(l.num_variables(),
                                         std::vector<double>(l.num_variables(), 0.0));
  for (std::size_t k = 0; k < values.size(); ++k) {
    dense[nlp.sparsity().hessian_rows[k]][nlp.sparsity().hessian_cols[k]] += values[k];
  }
  for (int r = 0; r < l.num_variables(); ++r) {
    for (int c = 0; c <= r; ++c) {
      EXPECT_TRUE(close(dense[r][c], fd[r][c], kTolerance))
          << "d2L/dz[" << r << "]dz[" << c << "]: assembled " << dense[r][c] << ", FD " << fd[r][c];
    }
  }
}

TEST_P(AssembledNlpTest, StructureIsLowerTriangularWithoutDuplicatesAndBlockDiagonal) {
  Scenario s =
      testing::with_zones(testing::small_scenario(GetParam().kind, 4, GetParam().num_targets));
  if (GetParam().num_uavs > 1) s = testing::with_team(s, GetParam().num_uavs, 45.0);
  const CollocationNlp nlp(s);
  const Layout& l = nlp.layout();
  const Sparsity& sp = nlp.sparsity();
  std::set<std::pair<int, int>> seen;
  for (std::size_t k = 0; k < sp.hessian_rows.size(); ++k) {
    EXPECT_GE(sp.hessian_rows[k], sp.hessian_cols[k]);
    EXPECT_TRUE(seen.insert({sp.hessian_rows[k], sp.hessian_cols[k]}).second) << "duplicate";
    // Hessian blocks of consecutive segments overlap only in a shared node: entries span
    // at most two nodes.
    EXPECT_LE(l.variable_stage(sp.hessian_rows[k]) - l.variable_stage(sp.hessian_cols[k]), 1);
  }
  seen.clear();
  for (std::size_t k = 0; k < sp.jacobian_rows.size(); ++k) {
    EXPECT_TRUE(seen.insert({sp.jacobian_rows[k], sp.jacobian_cols[k]}).second) << "duplicate";
    // A row of stage j (defects of segment j - 1, path rows at node j or segment j - 1's
    // midpoint) touches only nodes j - 1 and j: the KKT matrix is block-tridiagonal by stage.
    const int stage = l.constraint_stage(sp.jacobian_rows[k]);
    EXPECT_GE(sp.jacobian_cols[k], l.node_begin(stage - 1));
    EXPECT_LT(sp.jacobian_cols[k], l.node_begin(stage + 1));
  }
}

INSTANTIATE_TEST_SUITE_P(
    ObjectivesAndTargetCounts, AssembledNlpTest,
    ::testing::Values(Instance{ObjectiveKind::kQuadratic, 1}, Instance{ObjectiveKind::kNorm, 2},
                      Instance{ObjectiveKind::kExponential, 4},
                      Instance{ObjectiveKind::kUncertainty, 1},
                      Instance{ObjectiveKind::kUncertainty, 4},
                      Instance{ObjectiveKind::kQuadratic, 2, true},
                      Instance{ObjectiveKind::kUncertainty, 2, true},
                      Instance{ObjectiveKind::kUncertainty, 2, false, true},
                      Instance{ObjectiveKind::kUncertainty, 2, true, true},
                      Instance{ObjectiveKind::kUncertainty, 2, false, false, 2},
                      Instance{ObjectiveKind::kUncertainty, 2, true, false, 3}),
    [](const ::testing::TestParamInfo<Instance>& param_info) {
      return std::string(to_string(param_info.param.kind)) + "_K" +
             std::to_string(param_info.param.num_targets) +
             (param_info.param.refined ? "_refined_mesh" : "") +
             (param_info.param.windowed ? "_windows" : "") +
             (param_info.param.num_uavs > 1
                  ? "_" + std::to_string(param_info.param.num_uavs) + "_uavs"
                  : "");
    });

TEST(Layout, NodeMajorIndicesAndSegmentRows) {
  const Layout l(5, 3);  // n = 7, m = 2
  EXPECT_EQ(l.num_states(), 7);
  EXPECT_EQ(l.node_size(), 9);
  EXPECT_EQ(l.num_variables(), 6 * 9);
  EXPECT_EQ(l.num_constraints(), 5 * 7);
  EXPECT_EQ(l.state(2, Layout::kSpeed), 2 * 9 + 2);
  EXPECT_EQ(l.uncertainty(2, 1), 2 * 9 + 5);
  EXPECT_EQ(l.input(2, Layout::kBank), 2 * 9 + 8);
  EXPECT_EQ(l.target_row(3, 2), 3 * 7 + 6);
  const auto locals = l.target_locals(1, 2);
  EXPECT_EQ(locals[0], 9);        // N of node 1
  EXPECT_EQ(locals[5], 9 + 8);    // phi of node 1
  EXPECT_EQ(locals[6], 18);       // N of node 2
  EXPECT_EQ(locals[12], 9 + 6);   // U_2 of node 1
  EXPECT_EQ(locals[13], 18 + 6);  // U_2 of node 2
}

TEST(Layout, SegmentLocalsAreEveryEntryOfBothNodesOnce) {
  const Layout l(5, 3);
  const auto locals = l.target_locals(1, 2);
  std::set<int> expected;
  for (int node = 1; node <= 2; ++node) {
    for (int i = 0; i < Layout::kNumUavStates; ++i) expected.insert(l.state(node, i));
    for (int i = 0; i < Layout::kNumInputs; ++i) expected.insert(l.input(node, i));
    expected.insert(l.uncertainty(node, 2));
  }
  EXPECT_EQ(std::set<int>(locals.begin(), locals.end()), expected);
  EXPECT_EQ(locals.size(), expected.size());
  const auto uav = l.uav_locals(1);
  for (const UavLocal& entry : segment_uav_locals<generated::UavDefect>()) {
    EXPECT_EQ(uav[entry.local], locals[entry.local]);
  }
}

// Names every kernel the traversal hands out, by the kind it is handed out as.
struct KernelNames {
  std::set<std::string> constraints, objectives;
  template <Kernel K>
  void constraint(const Locals<K>&, const double*, int) {
    constraints.insert(K::kName);
  }
  template <Kernel K>
  void objective(const Locals<K>&, const double*) {
    objectives.insert(K::kName);
  }
};

template <class... K>
std::set<std::string> names_of(generated::KernelList<K...>) {
  return {K::kName...};
}

TEST(Blocks, TheTraversalUsesEveryGeneratedKernelAsItsKind) {
  KernelNames seen;
  for (ObjectiveKind kind : {ObjectiveKind::kQuadratic, ObjectiveKind::kNorm,
                             ObjectiveKind::kExponential, ObjectiveKind::kUncertainty}) {
    const Scenario s = testing::with_zones(testing::small_scenario(kind, 2, 1));
    const Layout layout(s.horizon.segments, s.num_modelled_targets(),
                        static_cast<int>(s.zones.size()), true);
    for_each_block(layout, KernelParameters(s, layout), seen);
  }
  for (int num_uavs : {2, 3}) {  // the team kernels and the separation rows
    const Scenario s = testing::with_team(
        testing::with_zones(testing::small_scenario(ObjectiveKind::kUncertainty, 2, 1)), num_uavs,
        30.0);
    const Layout layout(s.horizon.segments, s.num_modelled_targets(),
                        static_cast<int>(s.zones.size()), true, {}, {}, num_uavs, true);
    for_each_block(layout, KernelParameters(s, layout), seen);
  }
  std::set<std::string> constraints = names_of(generated::DefectKernels{});
  constraints.merge(names_of(generated::PathKernels{}));
  EXPECT_EQ(seen.constraints, constraints);
  EXPECT_EQ(seen.objectives, names_of(generated::ObjectiveKernels{}));
}

}  // namespace
}  // namespace iceplan

namespace iceplan {
namespace {

TEST(CollocationNlpEvaluation, NonFiniteValuesAreReportedAsFailure) {
  const Scenario s = testing::small_scenario(ObjectiveKind::kUncertainty, 3, 1);
  const CollocationNlp nlp(s);
  Eigen::VectorXd z = straight_flight_guess(s, nlp.layout());
  std::vector<double> g(nlp.layout().num_constraints());
  EXPECT_TRUE(nlp.constraints(z.data(), g.data()));
  z[nlp.layout().state(2, Layout::kSpeed)] = 0.0;  // tan(phi) / V with V = 0
  EXPECT_FALSE(nlp.constraints(z.data(), g.data()));
}

}  // namespace
}  // namespace iceplan

namespace iceplan {
namespace {

TEST(KernelParameters, DriftingTargetPositionsAreP0PlusVtAtNodesAndCollocationPoints) {
  Scenario s = testing::small_scenario(ObjectiveKind::kUncertainty, 5, 2, 2.0);
  s.planner.targets_constant_velocity = true;
  s.targets[1].drift_north_mps = 1.5;
  s.targets[1].drift_east_mps = -0.5;
  const Layout layout(5, 2);
  const KernelParameters params(s, layout);
  const Target& t = s.targets[1];
  for (int seg = 0; seg < 5; ++seg) {
    const double t0 = seg * 2.0, tc = t0 + 1.0, t1 = t0 + 2.0;
    const double* p = params.target(seg, 1);
    using K = generated::UncertaintyDefect;
    EXPECT_DOUBLE_EQ(p[K::kParamTargetNorth0], t.north_m + 1.5 * t0);
    EXPECT_DOUBLE_EQ(p[K::kParamTargetEast0], t.east_m - 0.5 * t0);
    EXPECT_DOUBLE_EQ(p[K::kParamTargetNorthMid], t.north_m + 1.5 * tc);
    EXPECT_DOUBLE_EQ(p[K::kParamTargetEastMid], t.east_m - 0.5 * tc);
    EXPECT_DOUBLE_EQ(p[K::kParamTargetNorth1], t.north_m + 1.5 * t1);
    EXPECT_DOUBLE_EQ(p[K::kParamTargetEast1], t.east_m - 0.5 * t1);
  }
  // Stationary in the planner's model unless it says constant_velocity.
  s.planner.targets_constant_velocity = false;
  const KernelParameters stationary(s, layout);
  EXPECT_DOUBLE_EQ(stationary.target(4, 1)[generated::UncertaintyDefect::kParamTargetNorth1],
                   t.north_m);
  // The distance objectives see the node-time position too.
  Scenario q = s;
  q.objective.kind = ObjectiveKind::kQuadratic;
  q.planner.targets_constant_velocity = true;
  const KernelParameters distance(q, Layout(5, 0));
  using generated::QuadraticDistance;
  EXPECT_DOUBLE_EQ(distance.distance_term(3, 1)[QuadraticDistance::kParamTargetNorth],
                   t.north_m + 1.5 * 6.0);
  EXPECT_DOUBLE_EQ(distance.distance_term(3, 1)[QuadraticDistance::kParamTargetEast],
                   t.east_m - 0.5 * 6.0);
}

}  // namespace
}  // namespace iceplan
