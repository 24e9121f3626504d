// The block kernels of the structured KKT solver against plain Eigen products, for the sizes
// a stage has and for sizes past the kernels' chunk and padding boundaries.
#include "kkt/small_kernels.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <random>
#include <vector>

namespace iceplan::kkt {
namespace {

using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor>;

Matrix random_matrix(int rows, int cols, std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Matrix m(rows, cols);
  for (int j = 0; j < cols; ++j) {
    for (int i = 0; i < rows; ++i) m(i, j) = g(rng);
  }
  return m;
}

// A well-conditioned unit lower triangular matrix with some exact zeros below the diagonal.
Matrix unit_lower(int n, std::mt19937& rng) {
  Matrix l = 0.3 * random_matrix(n, n, rng);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i <= j; ++i) l(i, j) = i == j ? 1.0 : 0.0;
    if (j + 2 < n) l(j + 2, j) = 0.0;
  }
  return l;
}

// Rows of `m` padded to kernels::padded(rows) with zeros.
Matrix padded_rows(const Matrix& m) {
  Matrix p = Matrix::Zero(kernels::padded(static_cast<int>(m.rows())), m.cols());
  p.topRows(m.rows()) = m;
  return p;
}

double rel(const Matrix& a, const Matrix& b) { return (a - b).norm() / (1.0 + b.norm()); }

constexpr int kSizes[] = {1, 2, 3, 4, 5, 7, 12, 14, 29, 130, 260};

TEST(SmallKernels, PaddingRoundsUpToWholeGroups) {
  EXPECT_EQ(kernels::padded(0), 0);
  EXPECT_EQ(kernels::padded(1), kernels::kRows);
  EXPECT_EQ(kernels::padded(kernels::kRows), kernels::kRows);
  EXPECT_EQ(kernels::padded(kernels::kRows + 1), 2 * kernels::kRows);
}

TEST(SmallKernels, TriangularSolvesInvertL) {
  std::mt19937 rng(1);
  for (int n : kSizes) {
    if (n > 130) continue;
    for (int nrhs : {1, 3}) {
      SCOPED_TRACE(::testing::Message() << "n " << n << " nrhs " << nrhs);
      const Matrix l = unit_lower(n, rng);
      Matrix b = random_matrix(n, nrhs, rng);
      // Leading zero rows give zero rows of the solution, which the transposed form skips.
      b.topRows(std::min(n, 2)).setZero();
      Matrix x = b;
      kernels::unit_lower_solve(n, nrhs, l.data(), n, x.data(), n);
      EXPECT_LT(rel(l * x, b), 1e-12);
      Matrix y = b;
      kernels::unit_lower_transpose_solve(n, nrhs, l.data(), n, y.data(), n);
      EXPECT_LT(rel(l.transpose() * y, b), 1e-12);
      // The transposed form: X^T := L^{-1} X^T on padded rows, identical to the column form.
      Matrix xt = padded_rows(b.transpose());
      std::vector<int> scratch(static_cast<std::size_t>(n));
      kernels::unit_lower_solve_transposed(static_cast<int>(xt.rows()), n, l.data(), n, xt.data(),
                                           static_cast<int>(xt.rows()), scratch.data());
      EXPECT_EQ(Matrix(xt.topRows(nrhs).transpose()), x);
      EXPECT_TRUE(xt.bottomRows(xt.rows() - nrhs).isZero(0.0));
    }
  }
}

TEST(SmallKernels, ProductsMatchEigen) {
  std::mt19937 rng(2);
  for (int m : kSizes) {
    for (int k : {1, 5, 13, 140}) {
      for (int n : {1, 2}) {
        for (double alpha : {1.0, -1.0}) {
          SCOPED_TRACE(::testing::Message() << "m " << m << " k " << k << " n " << n);
          const Matrix c0 = random_matrix(m, n, rng);
          const Matrix b = random_matrix(k, n, rng);
          const Matrix a = random_matrix(m, k, rng);  // C += alpha A B
          Matrix c = c0;
          kernels::gemm_nn(m, n, k, alpha, a.data(), m, b.data(), k, c.data(), m);
          const Matrix expected = c0 + alpha * a * b;
          EXPECT_LT(rel(c, expected), 1e-13);
          const Matrix at = a.transpose();
          Matrix c_t = c0;
          kernels::gemm_nn_transposed(m, n, k, alpha, at.data(), k, b.data(), k, c_t.data(), m);
          EXPECT_EQ(c_t, c) << "same sums in the same order";

          const Matrix a2 = random_matrix(k, m, rng);  // C += alpha A2^T B
          Matrix d = c0;
          kernels::gemm_tn(m, n, k, alpha, a2.data(), k, b.data(), k, d.data(), m);
          EXPECT_LT(rel(d, c0 + alpha * a2.transpose() * b), 1e-13);
          const Matrix a2t = padded_rows(a2.transpose());
          Matrix d_t = c0;
          kernels::gemm_tn_transposed(m, n, k, alpha, a2t.data(), static_cast<int>(a2t.rows()),
                                      b.data(), k, d_t.data(), m);
          EXPECT_EQ(d_t, d) << "same sums in the same order";
        }
      }
    }
  }
}

TEST(SmallKernels, SchurUpdateWritesExactlyTheLowerTriangle) {
  std::mt19937 rng(3);
  for (int m : kSizes) {
    for (int n : {1, 6, 14}) {
      SCOPED_TRACE(::testing::Message() << "m " << m << " n " << n);
      const Matrix w = random_matrix(n, m, rng);
      const Matrix z = random_matrix(n, m, rng);
      const Matrix c0 = random_matrix(m, m, rng);
      const Matrix wt = padded_rows(w.transpose());
      const Matrix zt = padded_rows(z.transpose());
      Matrix c = c0;
      kernels::schur_lower_update_transposed(m, n, wt.data(), zt.data(),
                                             static_cast<int>(wt.rows()), c.data(), m);
      const Matrix expected = c0 - w.transpose() * z;
      for (int j = 0; j < m; ++j) {
        for (int i = 0; i < m; ++i) {
          if (i >= j) {
            EXPECT_NEAR(c(i, j), expected(i, j), 1e-12 * (1.0 + std::abs(expected(i, j))));
          } else {
            EXPECT_EQ(c(i, j), c0(i, j)) << "above the diagonal (" << i << ", " << j << ")";
          }
        }
      }
    }
  }
}

// The _scalar forms (the baseline-x86-64 path) against the GCC-vector forms (the AVX2 path):
// the same sums in the same order, so the same bits, including exact zeros in L.
TEST(SmallKernels, ScalarFormsMatchTheVectorForms) {
  std::mt19937 rng(6);
  for (int m : kSizes) {
    for (int n : {1, 2, 6, 13, 14, 28}) {
      SCOPED_TRACE(::testing::Message() << "m " << m << " n " << n);
      const Matrix l = unit_lower(n, rng);
      const Matrix xt0 = padded_rows(random_matrix(m, n, rng));
      const int mp = static_cast<int>(xt0.rows());
      Matrix vector_form = xt0;
      Matrix scalar_form = xt0;
      std::vector<int> scratch(static_cast<std::size_t>(n));
      kernels::unit_lower_solve_transposed(mp, n, l.data(), n, vector_form.data(), mp,
                                           scratch.data());
      kernels::unit_lower_solve_transposed_scalar(mp, n, l.data(), n, scalar_form.data(), mp);
      EXPECT_EQ(vector_form, scalar_form);

      const Matrix wt = padded_rows(random_matrix(m, n, rng));
      const Matrix zt = padded_rows(random_matrix(m, n, rng));
      const Matrix c0 = random_matrix(m, m, rng);
      Matrix c_vector = c0;
      Matrix c_scalar = c0;
      kernels::schur_lower_update_transposed(m, n, wt.data(), zt.data(), mp, c_vector.data(), m);
      kernels::schur_lower_update_transposed_scalar(m, n, wt.data(), zt.data(), mp, c_scalar.data(),
                                                    m);
      EXPECT_EQ(c_vector, c_scalar);
    }
  }
}

TEST(SmallKernels, SymmetricProductReadsOnlyTheLowerTriangle) {
  std::mt19937 rng(4);
  for (int n : kSizes) {
    if (n > 130) continue;
    Matrix a = random_matrix(n, n, rng);
    const Matrix symmetric = Matrix(a.triangularView<Eigen::Lower>()) +
                             Matrix(a.triangularView<Eigen::StrictlyLower>()).transpose();
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < j; ++i) a(i, j) = 1e300;  // never read
    }
    const Matrix b = random_matrix(n, 2, rng);
    Matrix c = Matrix::Constant(n, 2, 7.0);  // overwritten (beta = 0)
    kernels::symm_lower(n, 2, a.data(), n, b.data(), n, c.data(), n);
    EXPECT_LT(rel(c, symmetric * b), 1e-13) << "n " << n;
  }
}

TEST(SmallKernels, GatherRowsTransposedPermutesAndPadsWithZeros) {
  std::mt19937 rng(5);
  const Matrix a = random_matrix(5, 3, rng);
  const int rows[] = {3, 0, 4, 1, 2};
  Matrix at = Matrix::Constant(kernels::padded(3), 5, -1.0);
  kernels::gather_rows_transposed(5, rows, 3, a.data(), 5, at.data(), static_cast<int>(at.rows()));
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(Matrix(at.col(k).head(3)), Matrix(a.row(rows[k]).transpose())) << "column " << k;
  }
  EXPECT_TRUE(at.bottomRows(at.rows() - 3).isZero(0.0)) << "padding rows are zeros";
}

}  // namespace
}  // namespace iceplan::kkt
