// Stages of different sizes through the structured linear solver as Ipopt drives it: random KKT
// systems [H + D, J^T; J, -delta_c I] (with the slacks of inequality rows, Ipopt's row order
// [x | s | y_c | y_d]) on a StageMap whose stages differ in their numbers of variables, of fixed
// variables, of equality and of inequality rows, zero included, against a dense reference.
// What a node-dependent state (a target's uncertainty on some nodes only) will make of the NLP.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "kkt/kkt_fixture.hpp"
#include "kkt/kkt_solver.hpp"
#include "kkt/stage_map.hpp"

namespace iceplan {
namespace {

using testing::AugmentedSystem;
using testing::SolverFixture;

struct StageShape {
  int variables = 0;
  int fixed = 0;  // of those, x_l == x_u
  int equalities = 0;
  int inequalities = 0;
};

struct SystemSpec {
  bool convex = true;       // H + D positive definite: the KKT inertia (n_x + n_s, n_c + n_d)
  double delta_c = 0.0;     // Ipopt's regularisation of the constraint block
  bool fixed_in_x = false;  // fixed_variable_treatment relax_bounds: they stay in x
  bool shuffled = true;     // the NLP's variables and rows not in stage order
};

// A random NLP on those stages and the augmented system Ipopt would build from it. A row of
// stage s involves variables of stages s - 1 and s (a defect or a path row ends at its stage).
struct StagedKkt {
  kkt::StageMap map;
  AugmentedSystem system;
  int num_x = 0;  // rows of x in the augmented system
  int num_c = 0;
  int num_d = 0;
};

StagedKkt make_staged_kkt(const std::vector<StageShape>& shapes, const SystemSpec& spec,
                          std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> log_barrier(-3.0, 4.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int S = static_cast<int>(shapes.size());
  StagedKkt out;
  kkt::StageMap& map = out.map;
  map.num_stages = S;
  for (int s = 0; s < S; ++s) {
    for (int i = 0; i < shapes[s].variables; ++i) {
      map.variable_stage.push_back(s);
      map.variable_fixed.push_back(i < shapes[s].fixed ? 1 : 0);
    }
    for (int i = 0; i < shapes[s].equalities + shapes[s].inequalities; ++i) {
      map.constraint_stage.push_back(s);
      map.constraint_equality.push_back(i < shapes[s].equalities ? 1 : 0);
    }
  }
  if (spec.shuffled) {
    // One permutation of the NLP's variables and one of its rows (variable_stage and
    // variable_fixed move together, as do the rows' stage and kind).
    auto permute = [&rng](auto& a, auto& b) {
      std::vector<int> p(a.size());
      std::iota(p.begin(), p.end(), 0);
      std::shuffle(p.begin(), p.end(), rng);
      auto a0 = a;
      auto b0 = b;
      for (std::size_t i = 0; i < p.size(); ++i) {
        a[i] = a0[p[i]];
        b[i] = b0[p[i]];
      }
    };
    permute(map.variable_stage, map.variable_fixed);
    permute(map.constraint_stage, map.constraint_equality);
  }
  const int n = static_cast<int>(map.variable_stage.size());
  const int m = static_cast<int>(map.constraint_stage.size());

  // Ipopt's x: the NLP's variables in order, without the fixed ones unless they stay.
  std::vector<int> x_index(n, -1);
  for (int i = 0; i < n; ++i) {
    if (spec.fixed_in_x || !map.variable_fixed[i]) x_index[i] = out.num_x++;
  }
  std::vector<int> c_index(m, -1), d_index(m, -1);
  for (int r = 0; r < m; ++r)
    (map.constraint_equality[r] ? c_index[r] = out.num_c++ : d_index[r] = out.num_d++);
  const int nx = out.num_x, nd = out.num_d, nc = out.num_c;
  AugmentedSystem& system = out.system;
  system.dim = nx + nd + nc + nd;
  system.num_constraints = nc + nd;
  auto slack = [&](int r) { return nx + d_index[r]; };
  auto y = [&](int r) {
    return c_index[r] >= 0 ? nx + nd + c_index[r] : nx + nd + nc + d_index[r];
  };
  // Triplets in either triangle, as a random pick: the solver must take both.
  auto add = [&](int r, int c, double v) {
    if (unit(rng) < 0.5) std::swap(r, c);
    system.add(r, c, v);
  };

  // Hessian of the Lagrangian: entries between variables of the same or neighbouring stages.
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(nx, nx);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j <= i; ++j) {
      if (x_index[i] < 0 || x_index[j] < 0) continue;
      if (std::abs(map.variable_stage[i] - map.variable_stage[j]) > 1 || unit(rng) < 0.3) continue;
      h(x_index[i], x_index[j]) = h(x_index[j], x_index[i]) = normal(rng);
    }
  }
  if (spec.convex) {
    for (int i = 0; i < nx; ++i) h(i, i) = h.row(i).cwiseAbs().sum() - std::abs(h(i, i)) + 0.1;
  }
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j <= i; ++j) {
      if (h(i, j) != 0.0) add(i, j, h(i, j));
    }
  }
  // Barrier terms D_x, D_s over Ipopt's range, and a delta_x = delta_s on every row of x and s.
  const double delta_x = 1e-4;
  for (int i = 0; i < nx + nd; ++i) system.add(i, i, std::pow(10.0, log_barrier(rng)));
  for (int i = 0; i < nx + nd; ++i) system.add(i, i, delta_x);

  // Jacobian rows on the stage's variables and the previous stage's (never an empty row), with
  // the slack's -I.
  for (int r = 0; r < m; ++r) {
    const int s = map.constraint_stage[r];
    std::vector<int> columns;
    for (int i = 0; i < n; ++i) {
      const int vs = map.variable_stage[i];
      if (x_index[i] >= 0 && (vs == s || vs == s - 1)) columns.push_back(x_index[i]);
    }
    const std::size_t kept = columns.empty() ? 0 : rng() % columns.size();
    for (std::size_t k = 0; k < columns.size(); ++k) {
      if (k == kept || unit(rng) < 0.7) add(y(r), columns[k], normal(rng));
    }
    if (d_index[r] >= 0) add(y(r), slack(r), -1.0);
    system.add(y(r), y(r), -spec.delta_c);
  }
  return out;
}

struct Inertia {
  int negative = 0;
  double min_abs = 0.0;  // relative to the largest |eigenvalue|
};

Inertia dense_inertia(const Eigen::MatrixXd& k) {
  const Eigen::VectorXd l =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(k, Eigen::EigenvaluesOnly).eigenvalues();
  Inertia in;
  in.negative = static_cast<int>((l.array() < 0.0).count());
  in.min_abs = l.cwiseAbs().minCoeff() / l.cwiseAbs().maxCoeff();
  return in;
}

struct Pattern {
  std::string name;
  std::vector<StageShape> shapes;
};

// Node j of a collocation NLP with `states` states and 2 inputs, the defects of segment j - 1
// (states of node j many) and `path` inequality rows in stage j, fixed initial states.
StageShape node(int states, int path, bool first = false) {
  return StageShape{states + 2, first ? states : 0, first ? 0 : states, first ? 0 : path};
}

std::vector<StageShape> uncertainty_on_some_nodes() {
  // 7 states on every node, 2 more (a target's uncertainty) on nodes 3..6 only.
  std::vector<StageShape> v{node(7, 0, true)};
  for (int j = 1; j < 10; ++j) v.push_back(node(j >= 3 && j <= 6 ? 9 : 7, j % 3));
  return v;
}

class StageSizes : public ::testing::TestWithParam<Pattern> {};

// For each pattern: systems convex and not, with delta_c 0 and > 0, fixed variables removed
// from x (Ipopt's make_parameter) or kept (relax_bounds). Told the true count of negative
// eigenvalues the solver succeeds with that count and the dense solution, for one and for
// several right-hand sides; told another count it reports the wrong inertia.
TEST_P(StageSizes, InertiaAndSolutionMatchDenseReference) {
  const std::vector<StageShape>& shapes = GetParam().shapes;
  int checked = 0;
  for (int trial = 0; trial < 16; ++trial) {
    SystemSpec spec;
    spec.convex = trial % 2 == 0;
    spec.delta_c = trial % 4 < 2 ? 0.0 : 1e-8;
    spec.fixed_in_x = trial % 8 >= 4;
    spec.shuffled = trial < 8 || trial % 2 == 1;
    std::mt19937 rng(977 * (trial + 1) + static_cast<unsigned>(shapes.size()));
    const StagedKkt kkt = make_staged_kkt(shapes, spec, rng);
    SCOPED_TRACE("trial " + std::to_string(trial) + ": convex " + std::to_string(spec.convex) +
                 " delta_c " + std::to_string(spec.delta_c) + " fixed in x " +
                 std::to_string(spec.fixed_in_x));
    const Eigen::MatrixXd dense = kkt.system.dense();
    const Inertia expected = dense_inertia(dense);
    ASSERT_GT(expected.min_abs, 1e-12) << "the reference must be clearly nonsingular";
    if (spec.convex) {
      ASSERT_EQ(expected.negative, kkt.num_c + kkt.num_d) << "the generator's KKT inertia";
    }

    std::normal_distribution<double> normal(0.0, 1.0);
    constexpr int kRhs = 3;
    Eigen::MatrixXd b(kkt.system.dim, kRhs);
    for (Eigen::Index i = 0; i < b.size(); ++i) b.data()[i] = normal(rng);
    const Eigen::MatrixXd reference = dense.fullPivLu().solve(b);
    const double tolerance = 1e-8 * (1.0 + reference.cwiseAbs().maxCoeff());

    SolverFixture fixture(kkt.map);
    Eigen::VectorXd x = b.col(0);
    ASSERT_EQ(fixture.factor_and_solve(kkt.system, x, expected.negative), Ipopt::SYMSOLVER_SUCCESS);
    EXPECT_EQ(fixture.solver().NumberOfNegEVals(), expected.negative);
    EXPECT_FALSE(fixture.solver().record().fell_back) << fixture.solver().record().fallback_reason;
    EXPECT_EQ(fixture.solver().record().mumps_factorizations, 0);
    EXPECT_LT((x - reference.col(0)).cwiseAbs().maxCoeff(), tolerance);

    // The same factorization for several right-hand sides at once (Ipopt's MultiSolve).
    Eigen::MatrixXd xs = b;
    ASSERT_EQ(fixture.solve_again(kkt.system, xs.data(), kRhs, expected.negative),
              Ipopt::SYMSOLVER_SUCCESS);
    EXPECT_LT((xs - reference).cwiseAbs().maxCoeff(), tolerance);
    EXPECT_EQ(fixture.solver().record().structured_factorizations, 1);

    Eigen::VectorXd again = b.col(0);
    EXPECT_EQ(fixture.factor_and_solve(kkt.system, again, expected.negative + 1),
              Ipopt::SYMSOLVER_WRONG_INERTIA);
    EXPECT_EQ(fixture.solver().NumberOfNegEVals(), expected.negative);
    ++checked;
  }
  EXPECT_EQ(checked, 16);
}

INSTANTIATE_TEST_SUITE_P(
    Patterns, StageSizes,
    ::testing::Values(
        Pattern{"UncertaintyOnSomeNodes", uncertainty_on_some_nodes()},
        // Growing and shrinking stages, every count different from its neighbours'.
        Pattern{"Mixed", {{3, 1, 0, 1}, {6, 0, 2, 3}, {2, 0, 4, 0}, {9, 2, 1, 5}, {4, 0, 3, 1}}},
        // Stages without any constraint row, first, in the middle and last.
        Pattern{"StagesWithoutRows",
                {{5, 0, 0, 0}, {4, 0, 3, 1}, {3, 0, 0, 0}, {6, 0, 2, 2}, {2, 0, 0, 0}}},
        // Rows only, in stages with no variable of their own, or only fixed ones.
        Pattern{"StagesWithoutFreeVariables",
                {{6, 0, 1, 0}, {0, 0, 2, 1}, {5, 0, 1, 0}, {3, 3, 1, 1}, {4, 0, 2, 0}}},
        // An empty stage (no variable, no row) between two that it decouples.
        Pattern{"EmptyStage",
                {{4, 0, 1, 1}, {5, 1, 3, 0}, {0, 0, 0, 0}, {4, 0, 1, 2}, {3, 0, 2, 0}}},
        // Inequalities only, and a stage with a single variable.
        Pattern{"InequalitiesOnly", {{3, 0, 0, 2}, {1, 0, 0, 3}, {4, 0, 0, 1}, {2, 0, 0, 4}}},
        Pattern{"SingleStage", {{7, 2, 2, 3}}}),
    [](const ::testing::TestParamInfo<Pattern>& p) { return p.param.name; });

// A stage's block is as large as its variables and rows make it: the structured solver learns
// stage blocks of those sizes (no padding to a common size) and keeps them for the next solve
// with the same stages, and learns new ones when the stages change size.
TEST(StageSizes, NextSolveWithResizedStagesIsLearnedAgain) {
  std::mt19937 rng(5);
  const StagedKkt first = make_staged_kkt({{4, 0, 0, 1}, {6, 0, 3, 1}, {4, 0, 3, 0}}, {}, rng);
  const StagedKkt resized = make_staged_kkt({{4, 0, 0, 1}, {8, 0, 5, 1}, {4, 0, 3, 2}}, {}, rng);
  SolverFixture fixture(first.map);
  const StagedKkt* solves[] = {&first, &resized, &first};
  for (int solve = 0; solve < 3; ++solve) {
    const StagedKkt* kkt = solves[solve];
    if (solve > 0) fixture.next_solve(kkt->map);
    const Eigen::MatrixXd dense = kkt->system.dense();
    const int negative = kkt->num_c + kkt->num_d;
    ASSERT_EQ(dense_inertia(dense).negative, negative);
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(kkt->system.dim, -1.0, 2.0);
    Eigen::VectorXd x = b;
    ASSERT_EQ(fixture.factor_and_solve(kkt->system, x, negative), Ipopt::SYMSOLVER_SUCCESS);
    EXPECT_EQ(fixture.solver().NumberOfNegEVals(), negative);
    EXPECT_FALSE(fixture.solver().record().fell_back) << fixture.solver().record().fallback_reason;
    const Eigen::VectorXd reference = dense.fullPivLu().solve(b);
    EXPECT_LT((x - reference).cwiseAbs().maxCoeff(), 1e-8 * (1.0 + reference.norm()));
  }
}

}  // namespace
}  // namespace iceplan
