// The structured linear solver as Ipopt drives it: KKT systems assembled from the real NLP at
// random points, in Ipopt's triplet format and row order, against a dense reference; and
// whole solves with both linear solvers.
#include "kkt/kkt_solver.hpp"

#include <gtest/gtest.h>
#include <IpIpoptApplication.hpp>

#include <unistd.h>

#include <Eigen/Dense>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "iceplan/report.hpp"
#include "iceplan/scenario.hpp"
#include "iceplan/solve.hpp"
#include "kkt/kkt_fixture.hpp"
#include "nlp/collocation_nlp.hpp"
#include "nlp/initial_guess.hpp"
#include "support/test_scenarios.hpp"

namespace iceplan {
namespace {

// The augmented system of an equality-constrained NLP: rows [x (free variables) | y_c].
using testing::AugmentedSystem;
using testing::SolverFixture;

struct Regularisation {
  double delta_x = 1e-4;  // Ipopt's inertia correction on the Hessian block
  double delta_c = 0.0;   // and on the constraint block
  bool zero_first_constraint_row = false;
  // The barrier terms' range, log10 (Ipopt's reach 1e10 and more near active bounds).
  double log_barrier_min = -3.0;
  double log_barrier_max = 4.0;
};

AugmentedSystem assemble(const CollocationNlp& nlp, const Eigen::VectorXd& z,
                         const Eigen::VectorXd& lambda, std::mt19937& rng,
                         const Regularisation& reg) {
  const Layout& layout = nlp.layout();
  const Sparsity& sparsity = nlp.sparsity();
  std::vector<int> free_index(layout.num_variables(), -1);
  int num_free = 0;
  for (int i = 0; i < layout.num_variables(); ++i) {
    if (nlp.lower_bounds()[i] != nlp.upper_bounds()[i]) free_index[i] = num_free++;
  }
  AugmentedSystem system;
  system.num_constraints = layout.num_constraints();
  system.dim = num_free + system.num_constraints;

  std::vector<double> hessian(sparsity.hessian_rows.size());
  nlp.hessian_values(z.data(), 1.0, lambda.data(), hessian.data());
  for (std::size_t k = 0; k < hessian.size(); ++k) {
    const int r = free_index[sparsity.hessian_rows[k]];
    const int c = free_index[sparsity.hessian_cols[k]];
    if (r >= 0 && c >= 0) system.add(r, c, hessian[k]);
  }
  // The barrier term of the bounded variables, as wide a range as Ipopt's.
  std::uniform_real_distribution<double> log_barrier(reg.log_barrier_min, reg.log_barrier_max);
  for (int i = 0; i < num_free; ++i) system.add(i, i, std::pow(10.0, log_barrier(rng)));
  for (int i = 0; i < num_free; ++i) system.add(i, i, reg.delta_x);

  std::vector<double> jacobian(sparsity.jacobian_rows.size());
  nlp.jacobian_values(z.data(), jacobian.data());
  for (std::size_t k = 0; k < jacobian.size(); ++k) {
    const int row = sparsity.jacobian_rows[k];
    const int c = free_index[sparsity.jacobian_cols[k]];
    const double v = reg.zero_first_constraint_row && row == 0 ? 0.0 : jacobian[k];
    if (c >= 0) system.add(num_free + row, c, v);
  }
  for (int row = 0; row < system.num_constraints; ++row) {
    system.add(num_free + row, num_free + row, -reg.delta_c);
  }
  return system;
}

struct Shape {
  int segments;
  int targets;
};

class RandomKkt : public ::testing::TestWithParam<Shape> {};

TEST_P(RandomKkt, InertiaIsExactAndSolutionMatchesDenseReference) {
  const Shape shape = GetParam();
  const Scenario scenario = testing::small_scenario(
      shape.targets > 0 ? ObjectiveKind::kUncertainty : ObjectiveKind::kQuadratic, shape.segments,
      shape.targets);
  CollocationNlp nlp(scenario);
  std::mt19937 rng(1234 + shape.segments * 10 + shape.targets);
  std::normal_distribution<double> noise(0.0, 1.0);
  const Eigen::VectorXd guess = initial_guess(scenario, nlp.layout());
  int solved = 0;
  for (int trial = 0; trial < 8; ++trial) {
    Eigen::VectorXd z = guess;
    for (Eigen::Index i = 0; i < z.size(); ++i) z[i] += 0.5 * noise(rng);
    Eigen::VectorXd lambda(nlp.layout().num_constraints());
    for (Eigen::Index i = 0; i < lambda.size(); ++i) lambda[i] = 10.0 * noise(rng);
    const Regularisation reg{trial % 2 == 0 ? 1e-4 : 1.0, trial % 4 < 2 ? 0.0 : 1e-8};
    const AugmentedSystem system = assemble(nlp, z, lambda, rng, reg);
    const Eigen::MatrixXd dense = system.dense();
    const Eigen::VectorXd eigenvalues =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(dense).eigenvalues();
    const int negative = static_cast<int>((eigenvalues.array() < 0.0).count());
    ASSERT_GT(eigenvalues.cwiseAbs().minCoeff(), 1e-10 * eigenvalues.cwiseAbs().maxCoeff())
        << "the reference must be clearly nonsingular";

    Eigen::VectorXd b(system.dim);
    for (Eigen::Index i = 0; i < b.size(); ++i) b[i] = noise(rng);
    SolverFixture fixture(nlp.stage_map());
    Eigen::VectorXd x = b;
    // Told the true count, the solver accepts; its own count is the true one.
    ASSERT_EQ(fixture.factor_and_solve(system, x, negative), Ipopt::SYMSOLVER_SUCCESS);
    EXPECT_EQ(fixture.solver().NumberOfNegEVals(), negative);
    EXPECT_FALSE(fixture.solver().record().fell_back) << fixture.solver().record().fallback_reason;
    const Eigen::VectorXd reference = dense.fullPivLu().solve(b);
    EXPECT_LT((x - reference).norm(), 1e-8 * (1.0 + reference.norm()));
    // Told another count, it reports the wrong inertia (Ipopt then regularises).
    Eigen::VectorXd again = b;
    EXPECT_EQ(fixture.factor_and_solve(system, again, negative + 1),
              Ipopt::SYMSOLVER_WRONG_INERTIA);
    ++solved;
  }
  EXPECT_EQ(solved, 8);
}

INSTANTIATE_TEST_SUITE_P(Shapes, RandomKkt,
                         ::testing::Values(Shape{1, 0}, Shape{2, 0}, Shape{30, 0}, Shape{1, 1},
                                           Shape{2, 1}, Shape{30, 1}, Shape{2, 4}, Shape{30, 4}),
                         [](const ::testing::TestParamInfo<Shape>& param_info) {
                           return "S" + std::to_string(param_info.param.segments) + "_K" +
                                  std::to_string(param_info.param.targets);
                         });

// Inequalities bring slack rows that the solver may eliminate before the stages (a positive 1x1
// pivot each): the inertia must stay the full system's and the solution its, whether the slack's
// diagonal (barrier term plus delta_x, two triplets as Ipopt may give them) is tiny or huge, and
// whether the slacks are eliminated or factored in their stages.
TEST(KktSolver, EliminatedSlacksKeepInertiaAndSolution) {
  constexpr int kStages = 4;
  constexpr int kVars = 3;  // per stage
  kkt::StageMap map;
  map.num_stages = kStages;
  for (int s = 0; s < kStages; ++s) {
    for (int v = 0; v < kVars; ++v) {
      map.variable_stage.push_back(s);
      map.variable_fixed.push_back(0);
    }
  }
  // NLP rows: per stage an inequality on its variables, then (from stage 1 on) an equality
  // linking it to the previous stage, and a second inequality on stages 2 and 3.
  struct Row {
    int stage;
    bool equality;
  };
  std::vector<Row> nlp_rows;
  for (int s = 0; s < kStages; ++s) {
    nlp_rows.push_back({s, false});
    if (s > 0) nlp_rows.push_back({s, true});
    if (s >= 2) nlp_rows.push_back({s, false});
  }
  for (const Row& row : nlp_rows) {
    map.constraint_stage.push_back(row.stage);
    map.constraint_equality.push_back(row.equality ? 1 : 0);
  }
  const int nx = kStages * kVars;
  int num_eq = 0, num_ineq = 0;
  for (const Row& row : nlp_rows) (row.equality ? num_eq : num_ineq) += 1;
  const int first_slack = nx;
  const int first_yc = nx + num_ineq;
  const int first_yd = first_yc + num_eq;

  std::mt19937 rng(77);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> log_barrier(-6.0, 6.0);
  // With and without triplets on the multipliers' diagonal (delta_c): the eliminated slack's
  // term is then added to or becomes that diagonal.
  for (const bool eliminate : {false, true}) {
    for (const bool multiplier_diagonal : {false, true}) {
      kkt::KktSolverSettings settings;
      settings.eliminate_slacks = eliminate;
      SolverFixture fixture(map, settings);
      for (int trial = 0; trial < 6; ++trial) {
        testing::AugmentedSystem system;
        system.dim = nx + 2 * num_ineq + num_eq;
        for (int s = 0; s < kStages; ++s) {
          for (int j = 0; j < kVars; ++j) {
            for (int i = j; i < kVars; ++i) {
              const double v = g(rng);
              system.add(s * kVars + i, s * kVars + j, i == j ? 2.0 + std::abs(v) : 0.3 * v);
            }
          }
        }
        int c = 0, d = 0;
        for (const Row& row : nlp_rows) {
          const int r = row.equality ? first_yc + c++ : first_yd + d;
          for (int v = 0; v < kVars; ++v) system.add(r, row.stage * kVars + v, g(rng));
          if (row.equality) {
            for (int v = 0; v < kVars; ++v) system.add(r, (row.stage - 1) * kVars + v, g(rng));
          } else {
            system.add(first_slack + d, first_slack + d, std::pow(10.0, log_barrier(rng)));
            system.add(first_slack + d, first_slack + d, trial % 2 ? 1e-4 : 0.0);
            system.add(r, first_slack + d, -1.0);
            ++d;
          }
          if (multiplier_diagonal) system.add(r, r, trial % 2 ? -1e-8 : 0.0);
        }
        const Eigen::MatrixXd dense = system.dense();
        const Eigen::VectorXd eigenvalues =
            Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(dense).eigenvalues();
        const int negative = static_cast<int>((eigenvalues.array() < 0.0).count());
        Eigen::VectorXd b(system.dim);
        for (Eigen::Index i = 0; i < b.size(); ++i) b[i] = g(rng);
        Eigen::VectorXd x = b;
        ASSERT_EQ(fixture.factor_and_solve(system, x, negative), Ipopt::SYMSOLVER_SUCCESS)
            << "trial " << trial;
        EXPECT_EQ(fixture.solver().NumberOfNegEVals(), negative);
        EXPECT_FALSE(fixture.solver().record().fell_back)
            << fixture.solver().record().fallback_reason;
        EXPECT_EQ(fixture.solver().record().eliminated_slacks, eliminate ? num_ineq : 0);
        const Eigen::VectorXd reference = dense.fullPivLu().solve(b);
        EXPECT_LT((dense * x - b).cwiseAbs().maxCoeff(),
                  1e-9 * (dense.cwiseAbs().maxCoeff() * x.cwiseAbs().maxCoeff() + 1.0))
            << "trial " << trial;
        EXPECT_LT((x - reference).norm(), 1e-6 * (1.0 + reference.norm())) << "trial " << trial;
        if (trial == 5) {  // the next solve of the same pattern (an mpc re-plan) solves it alike
          fixture.next_solve(map, settings);
          Eigen::VectorXd again = b;
          ASSERT_EQ(fixture.factor_and_solve(system, again, negative), Ipopt::SYMSOLVER_SUCCESS);
          EXPECT_EQ(again, x);
        }
      }
    }
  }
}

TEST(KktSolver, ZeroConstraintRowIsReportedSingular) {
  const Scenario scenario = testing::small_scenario(ObjectiveKind::kUncertainty, 4, 1);
  CollocationNlp nlp(scenario);
  std::mt19937 rng(7);
  const Eigen::VectorXd z = initial_guess(scenario, nlp.layout());
  const Eigen::VectorXd lambda = Eigen::VectorXd::Ones(nlp.layout().num_constraints());
  Regularisation reg;
  reg.zero_first_constraint_row = true;  // a defect with no Jacobian and delta_c = 0
  const AugmentedSystem system = assemble(nlp, z, lambda, rng, reg);
  SolverFixture fixture(nlp.stage_map());
  Eigen::VectorXd x = Eigen::VectorXd::Ones(system.dim);
  EXPECT_EQ(fixture.factor_and_solve(system, x, nlp.layout().num_constraints()),
            Ipopt::SYMSOLVER_SINGULAR);
  EXPECT_EQ(fixture.solver().record().singular_reports, 1);
  // With delta_c > 0 (what Ipopt does next) the same system is regular again.
  reg.delta_c = 1e-8;
  const AugmentedSystem regularised = assemble(nlp, z, lambda, rng, reg);
  Eigen::VectorXd y = Eigen::VectorXd::Ones(regularised.dim);
  EXPECT_EQ(fixture.factor_and_solve(regularised, y, nlp.layout().num_constraints()),
            Ipopt::SYMSOLVER_SUCCESS);
}

TEST(KktSolver, DuplicatedDefectIsSingularOnceQualityIsRaised) {
  // Two identical constraint rows: rank-deficient in floating point, not exactly. A stricter
  // pivot test (Ipopt's IncreaseQuality) must end in "singular", never in a wrong success.
  const Scenario scenario = testing::small_scenario(ObjectiveKind::kQuadratic, 3, 0);
  CollocationNlp nlp(scenario);
  std::mt19937 rng(11);
  const Eigen::VectorXd z = initial_guess(scenario, nlp.layout());
  const Eigen::VectorXd lambda = Eigen::VectorXd::Zero(nlp.layout().num_constraints());
  AugmentedSystem system = assemble(nlp, z, lambda, rng, Regularisation{});
  // Row 1 of g (segment 0's east defect) := row 0's entries: same stage, same columns.
  const int first_c = system.dim - system.num_constraints;
  const std::size_t original = system.values.size();
  for (std::size_t k = 0; k < original; ++k) {
    const int r = system.rows[k] - 1;
    const int c = system.cols[k] - 1;
    if (r == first_c + 1 && c < first_c) system.values[k] = 0.0;
    if (r == first_c && c < first_c) system.add(first_c + 1, c, system.values[k]);
  }
  kkt::KktSolverSettings settings;
  SolverFixture fixture(nlp.stage_map(), settings);
  Eigen::VectorXd x = Eigen::VectorXd::Ones(system.dim);
  Ipopt::ESymSolverStatus status =
      fixture.factor_and_solve(system, x, nlp.layout().num_constraints());
  int raised = 0;
  while (status != Ipopt::SYMSOLVER_SINGULAR && fixture.solver().IncreaseQuality()) {
    x.setOnes();
    status = fixture.factor_and_solve(system, x, nlp.layout().num_constraints());
    ++raised;
  }
  EXPECT_EQ(status, Ipopt::SYMSOLVER_SINGULAR) << "after " << raised << " IncreaseQuality calls";
  ASSERT_GT(raised, 0) << "the default tolerance must accept this system for what follows";

  // The next solve keeps the learned structure (same stages, same pattern) but not the quality
  // raised in this one: the same system is accepted again, with the same solution.
  for (int solve = 0; solve < 2; ++solve) {
    fixture.next_solve(nlp.stage_map(), settings);
    Eigen::VectorXd y = Eigen::VectorXd::Ones(system.dim);
    EXPECT_EQ(fixture.factor_and_solve(system, y, nlp.layout().num_constraints()),
              Ipopt::SYMSOLVER_SUCCESS);
    SolverFixture fresh(nlp.stage_map(), settings);
    Eigen::VectorXd fresh_y = Eigen::VectorXd::Ones(system.dim);
    EXPECT_EQ(fresh.factor_and_solve(system, fresh_y, nlp.layout().num_constraints()),
              Ipopt::SYMSOLVER_SUCCESS);
    EXPECT_EQ(y, fresh_y) << "a kept structure must factor exactly as a fresh one";
  }
}

// Ipopt answers a singular report with delta_c = 1e-8 mu^0.25 and, while the system stays
// singular, with a growing delta_x. Limited-memory Ipopt calls IncreaseQuality() when its
// Sherman-Morrison step is inaccurate, however accurate the factorization; the singularity
// threshold then was tol * max|K| alone: with barrier terms of 1e10 above every delta_c, and
// raised further by each delta_x, so that every system Ipopt regularised was singular again (a
// keep-out example ended Restoration_Failed; docs/benchmarks/2026-12-23-kkt-stages.md). A KKT
// system with a positive definite Hessian block and delta_c > 0 is regular with n_c negative
// eigenvalues whatever the quality asked, and is solved structured.
TEST(KktSolver, RegularisedSystemIsRegularAtEveryQuality) {
  const Scenario scenario = testing::small_scenario(ObjectiveKind::kUncertainty, 8, 1);
  CollocationNlp nlp(scenario);
  std::mt19937 rng(23);
  const Eigen::VectorXd z = initial_guess(scenario, nlp.layout());
  const Eigen::VectorXd lambda = Eigen::VectorXd::Ones(nlp.layout().num_constraints());
  const int negative = nlp.layout().num_constraints();
  SolverFixture fixture(nlp.stage_map());
  int qualities = 0;
  do {
    for (double delta_x : {0.0, 1e-4, 1.0, 1e4, 1e8}) {
      Regularisation reg{delta_x, 1e-8};  // Ipopt's delta_c at mu = 1
      reg.log_barrier_min = 6.0;
      reg.log_barrier_max = 10.0;
      const AugmentedSystem system = assemble(nlp, z, lambda, rng, reg);
      const Eigen::MatrixXd dense = system.dense();
      const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(system.dim, -1.0, 1.0);
      Eigen::VectorXd x = b;
      ASSERT_EQ(fixture.factor_and_solve(system, x, negative), Ipopt::SYMSOLVER_SUCCESS)
          << "quality raised " << qualities << " times, delta_x " << delta_x;
      EXPECT_EQ(fixture.solver().NumberOfNegEVals(), negative);
      const double scale = dense.cwiseAbs().maxCoeff();
      EXPECT_LE((dense * x - b).cwiseAbs().maxCoeff(),
                1e-10 * (scale * x.cwiseAbs().maxCoeff() + b.cwiseAbs().maxCoeff()));
    }
    ++qualities;
  } while (fixture.solver().IncreaseQuality());
  EXPECT_EQ(qualities, 7) << "1e-16, then 100 times stricter up to 1e-6, then no further";
  EXPECT_EQ(fixture.solver().record().singular_reports, 0);
  EXPECT_FALSE(fixture.solver().record().fell_back) << fixture.solver().record().fallback_reason;
}

SolveOptions quiet() {
  SolveOptions o;
  o.print_log = false;
  return o;
}

Scenario with_solver(Scenario s, LinearSolverKind kind) {
  s.solver.linear_solver = kind;
  return s;
}

void expect_optimal_and_flyable(const Scenario& s, const Solution& solution) {
  EXPECT_EQ(solution.summary.status, "Solve_Succeeded");
  EXPECT_LT(solution.summary.max_constraint_violation, 1e-6);
  EXPECT_LT(evaluate_plan(s, solution).rk4_max_position_deviation_m, 5.0);
}

class BothSolvers : public ::testing::TestWithParam<int> {};

TEST_P(BothSolvers, ReachOptimalFlyablePlans) {
  Scenario base;
  switch (GetParam()) {
    case 0:
      base = testing::row_b2();
      break;
    case 1:
      base = testing::row_b9();
      break;
    default:
      base = testing::small_scenario(ObjectiveKind::kUncertainty, 30, 4);
  }
  for (LinearSolverKind kind : {LinearSolverKind::kStructured, LinearSolverKind::kMumps}) {
    const Scenario s = with_solver(base, kind);
    const Solution solution = solve(s, quiet());
    SCOPED_TRACE(to_string(kind));
    expect_optimal_and_flyable(s, solution);
    EXPECT_EQ(solution.summary.linear_solver, to_string(kind));
    EXPECT_FALSE(solution.summary.linear_solver_fell_back) << solution.summary.fallback_reason;
    if (kind == LinearSolverKind::kStructured) {
      EXPECT_GT(solution.summary.structured_factorizations, solution.summary.iterations);
      EXPECT_EQ(solution.summary.mumps_factorizations, 0);
    } else {
      EXPECT_EQ(solution.summary.structured_factorizations, 0);
      EXPECT_GT(solution.summary.mumps_factorizations, solution.summary.iterations);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Rows, BothSolvers, ::testing::Values(0, 1, 2),
                         [](const ::testing::TestParamInfo<int>& param_info) {
                           return std::string(param_info.param == 0   ? "B2"
                                              : param_info.param == 1 ? "B9"
                                                                      : "FourTargets");
                         });

TEST(KktSolver, WellConditionedTinyProblemGivesTheSameIteratesWithBothSolvers) {
  Scenario s = testing::small_scenario(ObjectiveKind::kQuadratic, 2, 0);
  s.targets.push_back(testing::make_target("near", 20.0, 20.0));
  const Solution structured = solve(with_solver(s, LinearSolverKind::kStructured), quiet());
  const Solution mumps = solve(with_solver(s, LinearSolverKind::kMumps), quiet());
  ASSERT_TRUE(structured.summary.solved);
  ASSERT_TRUE(mumps.summary.solved);
  EXPECT_EQ(structured.summary.iterations, mumps.summary.iterations);
  EXPECT_LT((structured.z - mumps.z).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT(
      (structured.constraint_multipliers - mumps.constraint_multipliers).cwiseAbs().maxCoeff(),
      1e-6);
}

TEST(KktSolver, PlannerResolvesExactlyAsAFreshPlanner) {
  // The second solve of a Planner reuses the structured solver's structure: same iterates.
  const Scenario s = with_solver(testing::row_b9(), LinearSolverKind::kStructured);
  Planner planner(s, quiet());
  const Solution first = planner.solve(s);
  const Solution second = planner.solve(s);
  ASSERT_TRUE(first.summary.solved);
  EXPECT_EQ(second.summary.iterations, first.summary.iterations);
  EXPECT_EQ(second.summary.structured_factorizations, first.summary.structured_factorizations);
  EXPECT_EQ(second.z, first.z);
}

TEST(KktSolver, ForcedFailureFallsBackToMumpsAndKeepsThePlan) {
  const Scenario s = with_solver(testing::row_b9(), LinearSolverKind::kStructured);
  SolveOptions options = quiet();
  options.fail_structured_factorization_at = 5;
  const Solution solution = solve(s, options);
  expect_optimal_and_flyable(s, solution);
  EXPECT_TRUE(solution.summary.linear_solver_fell_back);
  EXPECT_EQ(solution.summary.fallback_after_factorizations, 5);
  EXPECT_EQ(solution.summary.structured_factorizations, 5);
  EXPECT_GT(solution.summary.mumps_factorizations, solution.summary.iterations);
  EXPECT_NE(solution.summary.fallback_reason.find("test hook"), std::string::npos);
}

TEST(KktSolver, LimitedMemoryHessianIsSolvedStructured) {
  Scenario s = with_solver(testing::row_b2(), LinearSolverKind::kStructured);
  s.solver.hessian = HessianMode::kLimitedMemory;
  const Solution solution = solve(s, quiet());
  EXPECT_TRUE(solution.summary.solved) << solution.summary.status;
  EXPECT_FALSE(solution.summary.linear_solver_fell_back) << solution.summary.fallback_reason;
  EXPECT_GT(solution.summary.structured_factorizations, 0);
}

// The solve that showed the defect RegularisedSystemIsRegularAtEveryQuality pins: the vessel
// example (two keep-out zones, a keep-in) on 50 segments with the limited-memory Hessian. Before,
// its structured solve ended Restoration_Failed after 62 iterations (every system after the
// fourth IncreaseQuality singular); MUMPS ends Maximum_Iterations_Exceeded. A BFGS trajectory
// amplifies 1e-12 differences, so a change of the NLP may move this solve elsewhere.
TEST(KktSolver, LimitedMemoryKeepOutExampleIsSolvedStructured) {
  const Scenario s = load_scenario(
      std::string(ICEPLAN_SOURCE_DIR) + "/scenarios/examples/iceberg_survey_from_vessel.yaml",
      {{"horizon.segments", "50"},
       {"solver.hessian", "bfgs"},
       {"solver.linear_solver", "structured"},
       // The example as the KKT work found it: with the field's bank floor BFGS ends
       // Restoration_Failed with MUMPS as with the structured solver (no KKT question).
       {"objective.min_bank_share", "0"}});
  const Solution solution = solve(s, quiet());
  EXPECT_TRUE(solution.summary.solved) << solution.summary.status;
  EXPECT_FALSE(solution.summary.linear_solver_fell_back) << solution.summary.fallback_reason;
  EXPECT_EQ(solution.summary.mumps_factorizations, 0);
}

TEST(KktSolver, ExtendedLimitedMemorySystemIsHandedToMumpsWithTheReason) {
  Scenario s = with_solver(testing::row_b2(), LinearSolverKind::kStructured);
  s.solver.hessian = HessianMode::kLimitedMemory;
  s.solver.ipopt.push_back({"limited_memory_aug_solver", std::string("extended")});
  const Solution solution = solve(s, quiet());
  EXPECT_TRUE(solution.summary.solved) << solution.summary.status;
  EXPECT_TRUE(solution.summary.linear_solver_fell_back);
  EXPECT_EQ(solution.summary.structured_factorizations, 0);
  EXPECT_NE(solution.summary.fallback_reason.find("rows"), std::string::npos)
      << solution.summary.fallback_reason;
}

// The debugging aid ICEPLAN_KKT_SHADOW factors every structured system with MUMPS too: over a
// whole solve of row B9 (with its inertia corrections), both report the same status and the
// same number of negative eigenvalues on every factorization, and the structured solution's
// residual is at least as small as the tolerance that would hand it to MUMPS.
TEST(KktSolver, ShadowMumpsAgreesOnInertiaOfEveryFactorizationOfASolve) {
  const std::string path = ::testing::TempDir() + "kkt_shadow_" + std::to_string(::getpid());
  std::remove(path.c_str());
  ::setenv("ICEPLAN_KKT_SHADOW", path.c_str(), 1);
  const Scenario s = with_solver(testing::row_b9(), LinearSolverKind::kStructured);
  const Solution solution = solve(s, quiet());
  ::unsetenv("ICEPLAN_KKT_SHADOW");
  ASSERT_TRUE(solution.summary.solved);
  std::ifstream in(path);
  std::string line;
  int factorizations = 0, solves = 0, wrong_inertia_requests = 0;
  while (std::getline(in, line)) {
    if (line.rfind("F ", 0) == 0) {
      ++factorizations;
      EXPECT_EQ(line.find("DIFFERS"), std::string::npos) << line;
      if (line.find("want -1") == std::string::npos) ++wrong_inertia_requests;
    } else if (line.rfind("S ", 0) == 0) {
      ++solves;
      double structured = 1.0;
      ASSERT_EQ(std::sscanf(line.c_str(), "S structured residual %lf", &structured), 1) << line;
      EXPECT_LE(structured, 1e-10) << line;
    }
  }
  std::remove(path.c_str());
  EXPECT_EQ(factorizations, solution.summary.structured_factorizations);
  EXPECT_GT(solves, solution.summary.iterations);
  EXPECT_GT(wrong_inertia_requests, 0);
}

TEST(KktSolver, RestorationPhaseRunsOnTheStructuredSolver) {
  Scenario s = with_solver(testing::row_b9(), LinearSolverKind::kStructured);
  s.solver.ipopt.push_back({"start_with_resto", std::string("yes")});
  const Solution solution = solve(s, quiet());
  EXPECT_TRUE(solution.summary.solved) << solution.summary.status;
  EXPECT_FALSE(solution.summary.linear_solver_fell_back) << solution.summary.fallback_reason;
}

}  // namespace
}  // namespace iceplan
