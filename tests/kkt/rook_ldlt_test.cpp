// The stage LDL^T (LAPACK dsytf2_rk's lower case, ported) against LAPACK's own dsytrf_rk on
// the matrices a KKT stage produces: indefinite, with zero diagonals (2x2 pivots), exact zero
// columns, tiny pivots, and sizes up to LAPACK's block size.
#include "kkt/rook_ldlt.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

extern "C" void dsytrf_rk_(const char* uplo, const int* n, double* a, const int* lda, double* e,
                           int* ipiv, double* work, const int* lwork, int* info,
                           std::size_t uplo_len);

namespace iceplan::kkt {
namespace {

struct Factors {
  std::vector<double> a, e;
  std::vector<int> ipiv;
  int info = 0;
};

Factors lapack(int n, std::vector<double> a) {
  Factors f;
  f.e.assign(std::size_t(std::max(n, 1)), -7.0);
  f.ipiv.assign(std::size_t(std::max(n, 1)), 0);
  std::vector<double> work(std::size_t(64) * std::max(n, 1));
  const int lwork = static_cast<int>(work.size());
  const char uplo = 'L';
  dsytrf_rk_(&uplo, &n, a.data(), &n, f.e.data(), f.ipiv.data(), work.data(), &lwork, &f.info, 1);
  f.a = std::move(a);
  return f;
}

Factors ported(int n, std::vector<double> a) {
  Factors f;
  f.e.assign(std::size_t(std::max(n, 1)), -7.0);
  f.ipiv.assign(std::size_t(std::max(n, 1)), 0);
  f.info = rook_ldlt_lower(n, a.data(), n, f.e.data(), f.ipiv.data());
  f.a = std::move(a);
  return f;
}

// A KKT-like block: the first `primal` rows a symmetric Hessian part (some of it negative),
// the rest constraint rows with a zero (or tiny) diagonal.
std::vector<double> kkt_block(int n, int primal, std::mt19937& rng, double constraint_diagonal) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> a(std::size_t(n) * n, 0.0);
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) {
      double v = 0.0;
      if (i < primal) {
        v = g(rng) * (i == j ? 3.0 : 0.5);
      } else if (j < primal) {
        v = g(rng);
      } else if (i == j) {
        v = constraint_diagonal;
      }
      a[i + std::size_t(j) * n] = v;
      if (i != j) a[j + std::size_t(i) * n] = 99.0;  // the strict upper triangle is never read
    }
  }
  return a;
}

void expect_same(int n, const Factors& got, const Factors& want) {
  EXPECT_EQ(got.info, want.info);
  for (int k = 0; k < n; ++k) EXPECT_EQ(got.ipiv[k], want.ipiv[k]) << "pivot " << k;
  for (int k = 0; k < n; ++k) {
    EXPECT_NEAR(got.e[k], want.e[k], 1e-12 * (1.0 + std::abs(want.e[k]))) << "e " << k;
  }
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) {
      const double w = want.a[i + std::size_t(j) * n];
      EXPECT_NEAR(got.a[i + std::size_t(j) * n], w, 1e-12 * (1.0 + std::abs(w)))
          << "(" << i << ", " << j << ")";
    }
  }
}

TEST(RookLdlt, MatchesLapackOnKktBlocks) {
  std::mt19937 rng(17);
  int two_by_two = 0;
  for (int n : {1, 2, 3, 5, 8, 12, 14, 28, 40, 64, 67, 80}) {
    for (int trial = 0; trial < 6; ++trial) {
      const int primal = trial % 3 == 0 ? n : (n * 7) / 12;
      const double diagonal = trial % 2 == 0 ? 0.0 : -1e-9;
      SCOPED_TRACE(::testing::Message() << "n " << n << " trial " << trial);
      const std::vector<double> a = kkt_block(n, primal, rng, diagonal);
      const Factors want = lapack(n, a);
      expect_same(n, ported(n, a), want);
      for (int k = 0; k < n; ++k) two_by_two += want.ipiv[k] < 0;
    }
  }
  EXPECT_GT(two_by_two, 20) << "the blocks must exercise 2x2 pivots";
}

TEST(RookLdlt, ZeroColumnsAreReportedAsLapackDoes) {
  std::mt19937 rng(5);
  const int n = 9;
  std::vector<double> a = kkt_block(n, 5, rng, 0.0);
  for (int i = 0; i < n; ++i) {  // row/column 3 and the last one exactly zero
    a[i + std::size_t(3) * n] = a[3 + std::size_t(i) * n] = 0.0;
    a[i + std::size_t(n - 1) * n] = a[n - 1 + std::size_t(i) * n] = 0.0;
  }
  const Factors want = lapack(n, a);
  ASSERT_GT(want.info, 0);
  expect_same(n, ported(n, a), want);
}

TEST(RookLdlt, TinyPivotsTakeTheDivisionBranch) {
  // |A(k,k)| below DBL_MIN: dsytf2_rk divides by the pivot instead of multiplying by its
  // reciprocal (which would overflow).
  const int n = 3;
  std::vector<double> a = {1e-310, 1e-311, 2e-311, 0.0, 1.0, 0.5, 0.0, 0.0, 2.0};
  expect_same(n, ported(n, a), lapack(n, a));
}

TEST(RookLdlt, EmptyMatrix) { EXPECT_EQ(rook_ldlt_lower(0, nullptr, 1, nullptr, nullptr), 0); }

}  // namespace
}  // namespace iceplan::kkt
