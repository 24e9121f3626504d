#include "kkt/block_tridiagonal_ldlt.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace iceplan::kkt {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

struct Inertia {
  int pos = 0;
  int neg = 0;
  int zero = 0;
};

// Signs of the exact eigenvalues; eigenvalues within rel_zero * max|lambda| count as zero so a
// test can assert that its matrix is safely away from singular (or really singular).
Inertia DenseInertia(const MatrixXd& k, double rel_zero = 1e-10) {
  Eigen::SelfAdjointEigenSolver<MatrixXd> eig(k, Eigen::EigenvaluesOnly);
  const VectorXd& l = eig.eigenvalues();
  const double big = l.size() ? l.cwiseAbs().maxCoeff() : 0.0;
  Inertia in;
  for (Eigen::Index i = 0; i < l.size(); ++i) {
    if (std::abs(l[i]) <= rel_zero * big) {
      ++in.zero;
    } else if (l[i] > 0) {
      ++in.pos;
    } else {
      ++in.neg;
    }
  }
  return in;
}

double MinAbsEigenvalueRelative(const MatrixXd& k) {
  Eigen::SelfAdjointEigenSolver<MatrixXd> eig(k, Eigen::EigenvaluesOnly);
  const VectorXd l = eig.eigenvalues().cwiseAbs();
  return l.minCoeff() / l.maxCoeff();
}

// Copies a dense symmetric matrix (in stage order) into the solver's blocks, asserting that it
// really is block tridiagonal. The strict upper triangle of each diagonal block is poisoned
// with NaN to prove it is never read.
void FillFromDense(const MatrixXd& k, BlockTridiagonalLdlt* ldlt) {
  const int S = ldlt->num_stages();
  ASSERT_EQ(k.rows(), ldlt->dimension());
  ldlt->set_zero();
  for (int s = 0; s < S; ++s) {
    const int n = ldlt->stage_size(s);
    const int o = ldlt->stage_offset(s);
    double* a = ldlt->diagonal_block(s);
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        a[i + j * n] = i >= j ? k(o + i, o + j) : std::numeric_limits<double>::quiet_NaN();
      }
    }
    if (s + 1 < S) {
      const int m = ldlt->stage_size(s + 1);
      const int om = ldlt->stage_offset(s + 1);
      double* b = ldlt->coupling_block(s);
      for (int j = 0; j < m; ++j) {
        for (int i = 0; i < n; ++i) b[i + j * n] = k(o + i, om + j);
      }
    }
    for (int t = s + 2; t < S; ++t) {
      const int ot = ldlt->stage_offset(t);
      ASSERT_EQ(k.block(o, ot, n, ldlt->stage_size(t)).cwiseAbs().sum(), 0.0)
          << "not block tridiagonal: stages " << s << "," << t;
    }
  }
}

MatrixXd RandomBlockTridiagonal(const std::vector<int>& sizes, std::mt19937_64& rng,
                                double coupling_scale = 0.5) {
  std::normal_distribution<double> g(0.0, 1.0);
  int dim = 0;
  for (int n : sizes) dim += n;
  MatrixXd k = MatrixXd::Zero(dim, dim);
  int o = 0;
  for (std::size_t s = 0; s < sizes.size(); ++s) {
    const int n = sizes[s];
    for (int j = 0; j < n; ++j) {
      for (int i = j; i < n; ++i) k(o + i, o + j) = k(o + j, o + i) = g(rng);
    }
    if (s + 1 < sizes.size()) {
      for (int j = 0; j < sizes[s + 1]; ++j) {
        for (int i = 0; i < n; ++i)
          k(o + i, o + n + j) = k(o + n + j, o + i) = coupling_scale * g(rng);
      }
    }
    o += n;
  }
  return k;
}

double RelErr(const MatrixXd& x, const MatrixXd& ref) {
  return (x - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff();
}

// ---------------------------------------------------------------------------------------------
// Random indefinite matrices.

struct Pattern {
  std::string name;
  std::vector<int> sizes;
};

std::vector<int> Repeat(int first, int middle, int count, int last) {
  std::vector<int> v{first};
  for (int i = 0; i < count; ++i) v.push_back(middle);
  v.push_back(last);
  return v;
}

class RandomIndefinite : public ::testing::TestWithParam<Pattern> {};

TEST_P(RandomIndefinite, SolutionAndInertiaMatchEigen) {
  const std::vector<int>& sizes = GetParam().sizes;
  BlockTridiagonalLdlt ldlt(sizes);
  for (int seed = 1; seed <= 20; ++seed) {
    std::mt19937_64 rng(1000 * seed + sizes.size());
    const MatrixXd k = RandomBlockTridiagonal(sizes, rng);
    const int dim = static_cast<int>(k.rows());
    FillFromDense(k, &ldlt);
    const Inertia expected = DenseInertia(k);
    ASSERT_EQ(expected.zero, 0) << "test matrix too close to singular, seed " << seed;

    ASSERT_TRUE(ldlt.factor()) << "seed " << seed << " failed at stage " << ldlt.failed_stage();
    EXPECT_EQ(ldlt.positive_eigenvalues(), expected.pos) << "seed " << seed;
    EXPECT_EQ(ldlt.negative_eigenvalues(), expected.neg) << "seed " << seed;
    EXPECT_EQ(ldlt.zero_eigenvalues(), 0);

    MatrixXd b = MatrixXd::NullaryExpr(dim, 1, [&] { return std::normal_distribution<>()(rng); });
    const MatrixXd ref = k.fullPivLu().solve(b);
    MatrixXd x = b;
    ldlt.solve(x.data(), 1);
    EXPECT_LT(RelErr(x, ref), 1e-9) << "seed " << seed << " growth " << ldlt.growth();

    // The stored blocks are the original matrix: multiply() reproduces b from the solution.
    MatrixXd y(dim, 1);
    ldlt.multiply(ref.data(), y.data());
    EXPECT_LT((y - k * ref).cwiseAbs().maxCoeff(), 1e-12 * (1 + b.cwiseAbs().maxCoeff()));
  }
}

INSTANTIATE_TEST_SUITE_P(Patterns, RandomIndefinite,
                         ::testing::Values(Pattern{"Collocation_2_10x8_8", Repeat(2, 10, 8, 8)},
                                           Pattern{"Collocation_2_10x30_8", Repeat(2, 10, 30, 8)},
                                           Pattern{"LeadingEmpty_0_5_5", {0, 5, 5}},
                                           Pattern{"SingleStage", {9}},
                                           Pattern{"SingleStage1x1", {1}},
                                           Pattern{"EmptyInMiddle", {3, 0, 4, 6}},
                                           Pattern{"TrailingEmpty", {4, 6, 0}},
                                           Pattern{"ScalarStages", {1, 1, 1, 1, 1, 1, 1}},
                                           Pattern{"Mixed", {1, 7, 3, 12, 2, 5}}),
                         [](const ::testing::TestParamInfo<Pattern>& p) { return p.param.name; });

TEST(BlockTridiagonalLdlt, EmptyMatrix) {
  for (const std::vector<int>& sizes : {std::vector<int>{}, {0}, {0, 0, 0}}) {
    BlockTridiagonalLdlt ldlt(sizes);
    EXPECT_EQ(ldlt.dimension(), 0);
    EXPECT_TRUE(ldlt.factor());
    EXPECT_EQ(ldlt.positive_eigenvalues() + ldlt.negative_eigenvalues() + ldlt.zero_eigenvalues(),
              0);
    ldlt.solve(nullptr, 3);  // No-op, must not touch the pointer.
  }
}

// Hand-checkable cases that force a 2x2 pivot and a 1x1 pivot of each sign.
TEST(BlockTridiagonalLdlt, SmallExactCases) {
  {
    BlockTridiagonalLdlt ldlt({2});
    double* a = ldlt.diagonal_block(0);
    a[0] = 0.0;
    a[1] = 3.0;  // Lower triangle only: a[2] (upper) is left unset (zero).
    a[3] = 0.0;
    ASSERT_TRUE(ldlt.factor());  // [0 3; 3 0] needs a 2x2 pivot; eigenvalues +-3.
    EXPECT_EQ(ldlt.positive_eigenvalues(), 1);
    EXPECT_EQ(ldlt.negative_eigenvalues(), 1);
    double x[2] = {3.0, 6.0};
    ldlt.solve(x, 1);
    EXPECT_NEAR(x[0], 2.0, 1e-15);
    EXPECT_NEAR(x[1], 1.0, 1e-15);
  }
  {
    BlockTridiagonalLdlt ldlt({1, 1});
    ldlt.diagonal_block(0)[0] = -2.0;
    ldlt.diagonal_block(1)[0] = 1.0;
    ldlt.coupling_block(0)[0] = 2.0;  // D_1 = 1 - 2 * (-1/2) * 2 = 3.
    ASSERT_TRUE(ldlt.factor());
    EXPECT_EQ(ldlt.negative_eigenvalues(), 1);
    EXPECT_EQ(ldlt.positive_eigenvalues(), 1);
    double x[2] = {0.0, 3.0};  // [-2 2; 2 1] x = [0; 3] -> x = [1; 1].
    ldlt.solve(x, 1);
    EXPECT_NEAR(x[0], 1.0, 1e-15);
    EXPECT_NEAR(x[1], 1.0, 1e-15);
  }
  {
    // The header's example of the stage-local pivoting limitation: [0 1; 1 0] as two stages.
    BlockTridiagonalLdlt ldlt({1, 1});
    ldlt.coupling_block(0)[0] = 1.0;
    EXPECT_FALSE(ldlt.factor());
    EXPECT_EQ(ldlt.failed_stage(), 0);
    EXPECT_EQ(ldlt.zero_eigenvalues(), 2);
  }
}

TEST(BlockTridiagonalLdlt, MultipleRightHandSides) {
  const std::vector<int> sizes = Repeat(2, 10, 12, 8);
  std::mt19937_64 rng(7);
  const MatrixXd k = RandomBlockTridiagonal(sizes, rng);
  BlockTridiagonalLdlt ldlt(sizes);
  FillFromDense(k, &ldlt);
  ASSERT_TRUE(ldlt.factor());
  const int nrhs = 6;
  const MatrixXd b = MatrixXd::Random(k.rows(), nrhs);
  const MatrixXd ref = k.fullPivLu().solve(b);
  MatrixXd x = b;
  ldlt.solve(x.data(), nrhs);
  EXPECT_LT(RelErr(x, ref), 1e-9);
  // Column j of a multi-RHS solve equals the single-RHS solve of column j, bit for bit is not
  // guaranteed by BLAS, so compare to tight tolerance.
  for (int j = 0; j < nrhs; ++j) {
    VectorXd xj = b.col(j);
    ldlt.solve(xj.data(), 1);
    EXPECT_LT((xj - x.col(j)).cwiseAbs().maxCoeff(), 1e-13 * x.cwiseAbs().maxCoeff());
  }
  MatrixXd r(k.rows(), nrhs);
  EXPECT_LT(ldlt.residual(x.data(), b.data(), r.data(), nrhs), 1e-12);
  EXPECT_LT((r - (b - k * x)).cwiseAbs().maxCoeff(), 1e-13);
}

TEST(BlockTridiagonalLdlt, FactorDoesNotModifyBlocksAndCanBeRepeated) {
  const std::vector<int> sizes{3, 5, 4};
  std::mt19937_64 rng(3);
  const MatrixXd k = RandomBlockTridiagonal(sizes, rng);
  BlockTridiagonalLdlt ldlt(sizes);
  FillFromDense(k, &ldlt);
  const std::vector<double> a1(ldlt.diagonal_block(1), ldlt.diagonal_block(1) + 25);
  ASSERT_TRUE(ldlt.factor());
  const int pos = ldlt.positive_eigenvalues();
  for (int i = 0; i < 25; ++i) {
    if (!std::isnan(a1[i])) {
      EXPECT_EQ(ldlt.diagonal_block(1)[i], a1[i]);
    }
  }
  ASSERT_TRUE(ldlt.factor());
  EXPECT_EQ(ldlt.positive_eigenvalues(), pos);
}

// factor() skips the zero rows and columns of the coupling blocks (a KKT stage's constraint rows
// meet no variable of the next stage): with rows and columns zeroed at the ends and inside, and
// one coupling block zero, the solution and inertia still match Eigen, solve_refined's residual
// is the dense one, and a refactorization after the zeros fill in uses the new pattern.
TEST(BlockTridiagonalLdlt, CouplingBlocksWithZeroRowsAndColumns) {
  const std::vector<int> sizes{6, 9, 7, 9, 5};
  std::mt19937_64 rng(11);
  const MatrixXd full = RandomBlockTridiagonal(sizes, rng);
  MatrixXd k = full;
  const auto zero_coupling = [&](int s, const std::vector<int>& rows,
                                 const std::vector<int>& cols) {
    BlockTridiagonalLdlt offsets(sizes);
    const int o = offsets.stage_offset(s);
    const int om = offsets.stage_offset(s + 1);
    for (int i : rows) {
      k.block(o + i, om, 1, sizes[s + 1]).setZero();
      k.block(om, o + i, sizes[s + 1], 1).setZero();
    }
    for (int j : cols) {
      k.block(o, om + j, sizes[s], 1).setZero();
      k.block(om + j, o, 1, sizes[s]).setZero();
    }
  };
  zero_coupling(0, {0, 4, 5}, {0, 3, 8});
  zero_coupling(1, {0, 1, 2, 3, 4, 5, 6, 7, 8}, {});
  zero_coupling(2, {2}, {1, 2, 7, 8});
  BlockTridiagonalLdlt ldlt(sizes);
  for (const MatrixXd* matrix : {static_cast<const MatrixXd*>(&k), &full}) {
    FillFromDense(*matrix, &ldlt);
    const Inertia expected = DenseInertia(*matrix);
    ASSERT_EQ(expected.zero, 0);
    ASSERT_TRUE(ldlt.factor());
    EXPECT_EQ(ldlt.positive_eigenvalues(), expected.pos);
    EXPECT_EQ(ldlt.negative_eigenvalues(), expected.neg);
    const MatrixXd b = MatrixXd::Random(matrix->rows(), 2);
    const MatrixXd ref = matrix->fullPivLu().solve(b);
    MatrixXd x(b.rows(), 2), work(b.rows(), 2), r(b.rows(), 2);
    const double refined = ldlt.solve_refined(b.data(), x.data(), work.data(), 2);
    EXPECT_LT(RelErr(x, ref), 1e-9);
    const double dense = ldlt.residual(x.data(), b.data(), r.data(), 2) /
                         (ldlt.scale() * x.cwiseAbs().maxCoeff() + b.cwiseAbs().maxCoeff());
    EXPECT_EQ(refined, dense);
  }
}

// A structurally nonzero entry can be numerically zero, of either sign, in one factorization and
// not in the next (a whole coupling column among them); set_pattern() must not change a bit of
// what factor(), solve() and solve_refined() give, since Ipopt's iterates would then differ.
TEST(BlockTridiagonalLdlt, PatternGivesTheSameBits) {
  const std::vector<int> sizes{6, 9, 7, 9, 5};
  std::mt19937_64 rng(23);
  BlockTridiagonalLdlt plain(sizes), patterned(sizes);
  const int dim = plain.dimension();
  const MatrixXd band = RandomBlockTridiagonal(sizes, rng);
  std::bernoulli_distribution structural(0.4);
  Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> in_pattern =
      Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic>::Constant(dim, dim, false);
  std::vector<int> rows, columns;
  for (int j = 0; j < dim; ++j) {
    for (int i = j; i < dim; ++i) {
      if (band(i, j) == 0.0 || (i != j && !structural(rng))) continue;
      in_pattern(i, j) = in_pattern(j, i) = true;
      // Either triangle, and some entries twice.
      rows.push_back(j % 2 ? i : j);
      columns.push_back(j % 2 ? j : i);
      if (i % 3 == 0) {
        rows.push_back(i);
        columns.push_back(j);
      }
    }
  }
  patterned.set_pattern(rows, columns);
  EXPECT_TRUE(patterned.has_pattern());
  EXPECT_FALSE(plain.has_pattern());

  const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  const int o1 = plain.stage_offset(1);
  const int o2 = plain.stage_offset(2);
  std::discrete_distribution<int> kind({6, 1, 1});  // value, +0.0, -0.0
  for (int round = 0; round < 6; ++round) {
    MatrixXd k = RandomBlockTridiagonal(sizes, rng);
    for (int j = 0; j < dim; ++j) {
      for (int i = j; i < dim; ++i) {
        double v = k(i, j);
        if (!in_pattern(i, j)) {
          v = 0.0;
        } else if (i != j) {
          const int which = kind(rng);
          v = which == 0 ? v : which == 1 ? 0.0 : -0.0;
        }
        k(i, j) = k(j, i) = v;
      }
    }
    if (round % 2 == 1) {  // column 3 of B_1 numerically zero (-0.0) where structural
      for (int i = o1; i < o2; ++i) {
        if (in_pattern(i, o2 + 3)) k(i, o2 + 3) = k(o2 + 3, i) = -0.0;
      }
    }
    FillFromDense(k, &plain);
    FillFromDense(k, &patterned);
    const bool ok = plain.factor();
    ASSERT_EQ(patterned.factor(), ok) << "round " << round;
    ASSERT_TRUE(ok) << "round " << round << " failed at stage " << plain.failed_stage();
    EXPECT_EQ(patterned.positive_eigenvalues(), plain.positive_eigenvalues());
    EXPECT_EQ(patterned.negative_eigenvalues(), plain.negative_eigenvalues());
    EXPECT_EQ(bits(patterned.scale()), bits(plain.scale()));
    EXPECT_EQ(bits(patterned.growth()), bits(plain.growth()));
    const MatrixXd b = MatrixXd::Random(dim, 2);
    MatrixXd x_plain = b, x_patterned = b;
    plain.solve(x_plain.data(), 2);
    patterned.solve(x_patterned.data(), 2);
    MatrixXd r_plain(dim, 2), r_patterned(dim, 2), w_plain(dim, 2), w_patterned(dim, 2);
    const double rel_plain = plain.solve_refined(b.data(), r_plain.data(), w_plain.data(), 2);
    const double rel_patterned =
        patterned.solve_refined(b.data(), r_patterned.data(), w_patterned.data(), 2);
    EXPECT_EQ(bits(rel_patterned), bits(rel_plain)) << "round " << round;
    for (int q = 0; q < 2 * dim; ++q) {
      ASSERT_EQ(bits(x_patterned.data()[q]), bits(x_plain.data()[q])) << "round " << round;
      ASSERT_EQ(bits(r_patterned.data()[q]), bits(r_plain.data()[q])) << "round " << round;
      ASSERT_EQ(bits(w_patterned.data()[q]), bits(w_plain.data()[q])) << "round " << round;
    }
  }
}

TEST(BlockTridiagonalLdlt, PatternOutsideTheBandThrows) {
  BlockTridiagonalLdlt ldlt({2, 3, 2});
  EXPECT_THROW(ldlt.set_pattern({0}, {5}), std::invalid_argument);  // stages 0 and 2
  EXPECT_THROW(ldlt.set_pattern({0}, {7}), std::invalid_argument);  // no row 7
  EXPECT_THROW(ldlt.set_pattern({0, 1}, {1}), std::invalid_argument);
  EXPECT_FALSE(ldlt.has_pattern());
  ldlt.set_pattern({4, 0}, {1, 3});
  EXPECT_TRUE(ldlt.has_pattern());
}

// ---------------------------------------------------------------------------------------------
// KKT matrices of a direct-collocation-like NLP: states (4) and controls (2) per stage, initial
// condition, defect x_{s+1} - A_s x_s - B_s u_s, one terminal constraint.

struct KktSpec {
  int stages = 12;
  double delta_x = 0.0;
  double delta_c = 0.0;
  bool convex_hessian = true;
  // Put the defect linking stages s and s+1 into stage s+1 (its last variable's stage). False
  // puts it into stage s, which makes the leading stage blocks rank deficient.
  bool defect_in_next_stage = true;
  // If >= 1, stage k gets an extra constraint that is a combination of two defect rows of the
  // same stage, making the Jacobian rank deficient.
  int dependent_row_stage = -1;
  unsigned seed = 1;
};

struct Kkt {
  MatrixXd k;
  std::vector<int> sizes;
  int num_vars = 0;
  int num_cons = 0;
};

Kkt MakeKkt(const KktSpec& spec) {
  constexpr int kNx = 4;
  constexpr int kNu = 2;
  const int S = spec.stages;
  std::mt19937_64 rng(spec.seed);
  std::normal_distribution<double> g(0.0, 1.0);

  // Variables in NLP order.
  std::vector<int> var_stage;
  std::vector<int> stage_var_begin(S);
  for (int s = 0; s < S; ++s) {
    stage_var_begin[s] = static_cast<int>(var_stage.size());
    const int nv = kNx + (s + 1 < S ? kNu : 0);
    for (int i = 0; i < nv; ++i) var_stage.push_back(s);
  }
  const int nvar = static_cast<int>(var_stage.size());

  // Constraint Jacobian rows with their assigned stage.
  std::vector<VectorXd> rows;
  std::vector<int> con_stage;
  auto add = [&](const VectorXd& r, int s) {
    rows.push_back(r);
    con_stage.push_back(s);
  };
  for (int i = 0; i < kNx; ++i) {
    VectorXd r = VectorXd::Zero(nvar);
    r[stage_var_begin[0] + i] = 1.0;
    add(r, 0);
  }
  std::vector<std::vector<int>> defect_rows(S);
  for (int s = 0; s + 1 < S; ++s) {
    for (int i = 0; i < kNx; ++i) {
      VectorXd r = VectorXd::Zero(nvar);
      for (int j = 0; j < kNx; ++j) r[stage_var_begin[s] + j] = -((i == j) + 0.1 * g(rng));
      for (int j = 0; j < kNu; ++j) r[stage_var_begin[s] + kNx + j] = -0.1 * g(rng);
      r[stage_var_begin[s + 1] + i] = 1.0;
      const int owner = spec.defect_in_next_stage ? s + 1 : s;
      defect_rows[owner].push_back(static_cast<int>(rows.size()));
      add(r, owner);
    }
  }
  {
    VectorXd r = VectorXd::Zero(nvar);
    for (int j = 0; j < kNx; ++j) r[stage_var_begin[S - 1] + j] = g(rng);
    add(r, S - 1);
  }
  if (spec.dependent_row_stage >= 1) {
    const std::vector<int>& d = defect_rows[spec.dependent_row_stage];
    add(0.7 * rows[d[0]] - 1.3 * rows[d[2]], spec.dependent_row_stage);
  }
  const int ncon = static_cast<int>(rows.size());

  // Block-tridiagonal Hessian over stages.
  MatrixXd h = MatrixXd::Zero(nvar, nvar);
  for (int i = 0; i < nvar; ++i) {
    for (int j = 0; j <= i; ++j) {
      if (var_stage[i] - var_stage[j] <= 1) h(i, j) = h(j, i) = 0.3 * g(rng);
    }
  }
  if (spec.convex_hessian) {
    for (int i = 0; i < nvar; ++i) h(i, i) = h.row(i).cwiseAbs().sum() + 1.0;  // Gershgorin PD.
  }

  // Stage ordering: stage s = [its variables, its constraints].
  std::vector<int> var_pos(nvar), con_pos(ncon);
  Kkt out;
  out.num_vars = nvar;
  out.num_cons = ncon;
  int pos = 0;
  for (int s = 0; s < S; ++s) {
    const int begin = pos;
    for (int i = 0; i < nvar; ++i) {
      if (var_stage[i] == s) var_pos[i] = pos++;
    }
    for (int c = 0; c < ncon; ++c) {
      if (con_stage[c] == s) con_pos[c] = pos++;
    }
    out.sizes.push_back(pos - begin);
  }
  const int dim = nvar + ncon;
  out.k = MatrixXd::Zero(dim, dim);
  for (int i = 0; i < nvar; ++i) {
    for (int j = 0; j < nvar; ++j) out.k(var_pos[i], var_pos[j]) = h(i, j);
    out.k(var_pos[i], var_pos[i]) += spec.delta_x;
  }
  for (int c = 0; c < ncon; ++c) {
    for (int j = 0; j < nvar; ++j) {
      out.k(con_pos[c], var_pos[j]) = out.k(var_pos[j], con_pos[c]) = rows[c][j];
    }
    out.k(con_pos[c], con_pos[c]) = -spec.delta_c;
  }
  return out;
}

TEST(Kkt, ConvexHessianFullRankJacobianHasKktInertia) {
  for (double delta_c : {0.0, 1e-8}) {
    for (unsigned seed = 1; seed <= 10; ++seed) {
      KktSpec spec;
      spec.seed = seed;
      spec.delta_x = 1e-4;
      spec.delta_c = delta_c;
      const Kkt kkt = MakeKkt(spec);
      const Inertia expected = DenseInertia(kkt.k);
      ASSERT_EQ(expected.pos, kkt.num_vars);  // Sanity check of the generator itself.
      ASSERT_EQ(expected.neg, kkt.num_cons);

      BlockTridiagonalLdlt ldlt(kkt.sizes);
      FillFromDense(kkt.k, &ldlt);
      ASSERT_TRUE(ldlt.factor()) << "seed " << seed << " stage " << ldlt.failed_stage();
      EXPECT_EQ(ldlt.positive_eigenvalues(), kkt.num_vars);
      EXPECT_EQ(ldlt.negative_eigenvalues(), kkt.num_cons);
      EXPECT_EQ(ldlt.zero_eigenvalues(), 0);

      const VectorXd b = VectorXd::Random(kkt.k.rows());
      const VectorXd ref = kkt.k.fullPivLu().solve(b);
      VectorXd x = b;
      ldlt.solve(x.data(), 1);
      EXPECT_LT(RelErr(x, ref), 1e-9);
    }
  }
}

// Ipopt's inertia correction: raise delta_x until the inertia is (n_x, n_c). Every intermediate
// (wrong) inertia must agree with the exact eigenvalues too.
TEST(Kkt, InertiaCorrectionLoopOnIndefiniteHessian) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    KktSpec spec;
    spec.seed = seed;
    spec.convex_hessian = false;
    spec.delta_c = 0.0;
    double delta_x = 0.0;
    bool corrected = false;
    for (int attempt = 0; attempt < 40 && !corrected; ++attempt) {
      spec.delta_x = delta_x;
      const Kkt kkt = MakeKkt(spec);
      BlockTridiagonalLdlt ldlt(kkt.sizes);
      FillFromDense(kkt.k, &ldlt);
      const Inertia expected = DenseInertia(kkt.k);
      if (ldlt.factor()) {
        EXPECT_EQ(expected.zero, 0);
        EXPECT_EQ(ldlt.positive_eigenvalues(), expected.pos) << "delta_x " << delta_x;
        EXPECT_EQ(ldlt.negative_eigenvalues(), expected.neg) << "delta_x " << delta_x;
        corrected = ldlt.negative_eigenvalues() == kkt.num_cons;
        if (corrected) {
          const VectorXd b = VectorXd::Random(kkt.k.rows());
          VectorXd x(b.size()), work(b.size());
          EXPECT_LT(ldlt.solve_refined(b.data(), x.data(), work.data()), 1e-14);
          EXPECT_LT(RelErr(x, kkt.k.fullPivLu().solve(b)), 1e-9);
        }
      } else {
        // Singular for this delta_x is legitimate only if K (or a leading stage block) is
        // nearly singular; with random data that should not happen.
        ADD_FAILURE() << "unexpected singular at delta_x " << delta_x << " seed " << seed;
      }
      delta_x = delta_x == 0.0 ? 1e-4 : 8.0 * delta_x;
    }
    EXPECT_TRUE(corrected) << "seed " << seed;
  }
}

// ---------------------------------------------------------------------------------------------
// Singular matrices.

TEST(Singular, ZeroDiagonalBlockWithZeroCoupling) {
  const std::vector<int> sizes{3, 4, 3};
  std::mt19937_64 rng(11);
  MatrixXd k = RandomBlockTridiagonal(sizes, rng);
  k.block(3, 0, 4, 10).setZero();
  k.block(0, 3, 10, 4).setZero();
  BlockTridiagonalLdlt ldlt(sizes);
  FillFromDense(k, &ldlt);
  EXPECT_FALSE(ldlt.factor());
  EXPECT_FALSE(ldlt.factored());
  EXPECT_EQ(ldlt.failed_stage(), 1);
  EXPECT_GE(ldlt.zero_eigenvalues(), 4);
  EXPECT_EQ(ldlt.positive_eigenvalues() + ldlt.negative_eigenvalues() + ldlt.zero_eigenvalues(),
            10);
}

// A non-finite residual entry anywhere (not only the last one scanned) makes the residual and
// the refined solve's relative residual NaN, which fails every tolerance test (KktSolver then
// hands the solve to MUMPS).
TEST(BlockTridiagonalLdlt, NonFiniteResidualIsNaN) {
  const std::vector<int> sizes{3, 4, 3};
  std::mt19937_64 rng(9);
  const MatrixXd k = RandomBlockTridiagonal(sizes, rng);
  BlockTridiagonalLdlt ldlt(sizes);
  FillFromDense(k, &ldlt);
  ASSERT_TRUE(ldlt.factor());
  const int dim = ldlt.dimension();
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), HUGE_VAL}) {
    for (int at : {0, 5, dim - 1}) {
      std::vector<double> b(dim, 1.0), x(dim, 0.5), r(dim);
      x[at] = bad;
      EXPECT_TRUE(std::isnan(ldlt.residual(x.data(), b.data(), r.data()))) << at << " " << bad;
      b[at] = bad;
      std::vector<double> y(dim), w(dim);
      EXPECT_TRUE(std::isnan(ldlt.solve_refined(b.data(), y.data(), w.data()))) << at << " " << bad;
    }
  }
}

TEST(Singular, NonFiniteEntriesFail) {
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), HUGE_VAL}) {
    const std::vector<int> sizes{3, 4, 3};
    std::mt19937_64 rng(5);
    MatrixXd k = RandomBlockTridiagonal(sizes, rng);
    BlockTridiagonalLdlt ldlt(sizes);
    FillFromDense(k, &ldlt);
    ldlt.diagonal_block(1)[2] = bad;  // Lower triangle, row 2 col 0 of stage 1.
    EXPECT_FALSE(ldlt.factor()) << bad;
    EXPECT_GT(ldlt.zero_eigenvalues(), 0);
  }
}

TEST(Singular, AllZeroMatrix) {
  BlockTridiagonalLdlt ldlt({2, 3});
  ldlt.set_zero();
  EXPECT_FALSE(ldlt.factor());
  EXPECT_EQ(ldlt.zero_eigenvalues(), 5);
}

TEST(Singular, RankDeficientJacobianWithoutDeltaC) {
  for (int stage : {1, 5, 11}) {
    for (unsigned seed = 1; seed <= 10; ++seed) {
      KktSpec spec;
      spec.seed = seed;
      spec.delta_x = 1e-4;
      spec.delta_c = 0.0;
      spec.dependent_row_stage = stage;
      const Kkt kkt = MakeKkt(spec);
      ASSERT_LT(MinAbsEigenvalueRelative(kkt.k), 1e-14);  // Really singular.
      BlockTridiagonalLdlt ldlt(kkt.sizes);
      FillFromDense(kkt.k, &ldlt);
      EXPECT_FALSE(ldlt.factor()) << "stage " << stage << " seed " << seed;
      EXPECT_GT(ldlt.zero_eigenvalues(), 0);
      EXPECT_EQ(ldlt.failed_stage(), stage);
    }
  }
}

// Ipopt's fix for a singular KKT matrix is delta_c > 0: same Jacobian, now the factorization
// must succeed with the KKT inertia. increase_quality() then makes a too-small delta_c count
// as singular again.
TEST(Singular, DeltaCRegularizesAndIncreaseQualityTightens) {
  KktSpec spec;
  spec.delta_x = 1e-4;
  spec.dependent_row_stage = 5;
  spec.delta_c = 1e-10;
  const Kkt kkt = MakeKkt(spec);
  BlockTridiagonalLdlt ldlt(kkt.sizes);
  FillFromDense(kkt.k, &ldlt);
  ASSERT_TRUE(ldlt.factor());
  EXPECT_EQ(ldlt.positive_eigenvalues(), kkt.num_vars);
  EXPECT_EQ(ldlt.negative_eigenvalues(), kkt.num_cons);
  EXPECT_TRUE(ldlt.increase_quality());  // 1e-12
  EXPECT_TRUE(ldlt.increase_quality());  // 1e-10
  EXPECT_DOUBLE_EQ(ldlt.pivot_tolerance(), 1e-10);
  EXPECT_FALSE(ldlt.factor());
  while (ldlt.increase_quality()) {
  }
  EXPECT_DOUBLE_EQ(ldlt.pivot_tolerance(), 1e-6);
}

// The documented limitation: pivoting is only within a stage. With defects assigned to the
// stage of their first variable, stage 0 holds 8 constraints on 6 variables, so D_0 is
// singular although K is not. The solver must say "singular", not return a wrong inertia.
TEST(Limitation, SingularLeadingBlockOfNonsingularMatrixIsReportedSingular) {
  KktSpec spec;
  spec.defect_in_next_stage = false;
  spec.delta_x = 1e-4;
  spec.delta_c = 0.0;
  const Kkt kkt = MakeKkt(spec);
  const Inertia expected = DenseInertia(kkt.k);
  ASSERT_EQ(expected.zero, 0);
  ASSERT_EQ(expected.neg, kkt.num_cons);
  BlockTridiagonalLdlt ldlt(kkt.sizes);
  FillFromDense(kkt.k, &ldlt);
  EXPECT_FALSE(ldlt.factor());
  EXPECT_EQ(ldlt.failed_stage(), 0);

  // With delta_c > 0 the leading blocks are nonsingular: inertia is exact (Haynsworth) but the
  // O(1/delta_c) Schur complements show up as growth, which refinement repairs.
  spec.delta_c = 1e-8;
  const Kkt reg = MakeKkt(spec);
  FillFromDense(reg.k, &ldlt);
  ASSERT_TRUE(ldlt.factor());
  EXPECT_EQ(ldlt.positive_eigenvalues(), reg.num_vars);
  EXPECT_EQ(ldlt.negative_eigenvalues(), reg.num_cons);
  EXPECT_GT(ldlt.growth(), 1e6);
  const VectorXd b = VectorXd::Random(reg.k.rows());
  VectorXd x(b.size()), work(b.size());
  const double rel = ldlt.solve_refined(b.data(), x.data(), work.data(), 1, 5);
  EXPECT_LT(rel, 1e-14);
}

}  // namespace
}  // namespace iceplan::kkt
