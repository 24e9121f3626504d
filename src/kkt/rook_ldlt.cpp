#include "kkt/rook_ldlt.hpp"

#include "kkt/vector_clones.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

namespace iceplan::kkt {
namespace {

// BLAS idamax, 0-based: the first index of the largest |x_i| over `count` >= 1 entries.
int max_abs_index(int count, const double* x, std::ptrdiff_t stride) {
  int index = 0;
  double largest = std::abs(x[0]);
  for (int i = 1; i < count; ++i) {
    const double v = std::abs(x[i * stride]);
    if (v > largest) {
      index = i;
      largest = v;
    }
  }
  return index;
}

// BLAS dsyr, lower triangle, unit stride: A := A + alpha x x^T.
void symmetric_rank1_lower(int count, double alpha, const double* __restrict x,
                           double* __restrict a, int lda) {
  for (int j = 0; j < count; ++j) {
    if (x[j] == 0.0) continue;
    const double temp = alpha * x[j];
    double* aj = a + std::size_t(j) * lda;
    for (int i = j; i < count; ++i) aj[i] += x[i] * temp;
  }
}

// Rows of a 2x2 pivot's update whose multipliers fit the stack buffer (larger blocks divide
// per element, as dsytf2_rk does). A stage of three UAVs on twenty targets has 106 rows.
constexpr int kQuotientRows = 256;

}  // namespace

// Comments give the Fortran statements of dsytf2_rk.f (LAPACK 3.11.0, UPLO = 'L'), whose
// indices are 1-based; the code is 0-based.
ICEPLAN_KKT_VECTOR_CLONES
int rook_ldlt_lower(int n, double* a, int lda, double* e, int* ipiv) {
  if (n <= 0) return 0;
  const double alpha = (1.0 + std::sqrt(17.0)) / 8.0;
  const double sfmin = std::numeric_limits<double>::min();  // DLAMCH('S')
  const auto at = [a, lda](int i, int j) -> double& { return a[i + std::size_t(j) * lda]; };
  int info = 0;
  e[n - 1] = 0.0;
  int k = 0;
  while (k < n) {
    int kstep = 1;
    int p = k;
    const double absakk = std::abs(at(k, k));
    int imax = k;
    double colmax = 0.0;
    if (k < n - 1) {  // IMAX = K + IDAMAX(N-K, A(K+1,K), 1)
      imax = k + 1 + max_abs_index(n - k - 1, &at(k + 1, k), 1);
      colmax = std::abs(at(imax, k));
    }
    int kp = k;
    if (std::max(absakk, colmax) == 0.0) {
      // Column k is zero: D(k,k) = 0 and no elimination.
      if (info == 0) info = k + 1;
      kp = k;
      if (k < n - 1) e[k] = 0.0;
    } else {
      if (!(absakk < alpha * colmax)) {
        kp = k;  // no interchange, 1x1 pivot
      } else {
        bool done = false;
        int jmax = k;  // keeps its value across the loop, as the Fortran variable does
        while (!done) {
          double rowmax = 0.0;
          if (imax != k) {  // JMAX = K - 1 + IDAMAX(IMAX-K, A(IMAX,K), LDA)
            jmax = k + max_abs_index(imax - k, &at(imax, k), lda);
            rowmax = std::abs(at(imax, jmax));
          }
          if (imax < n - 1) {  // ITEMP = IMAX + IDAMAX(N-IMAX, A(IMAX+1,IMAX), 1)
            const int itemp = imax + 1 + max_abs_index(n - imax - 1, &at(imax + 1, imax), 1);
            const double dtemp = std::abs(at(itemp, imax));
            if (dtemp > rowmax) {
              rowmax = dtemp;
              jmax = itemp;
            }
          }
          if (!(std::abs(at(imax, imax)) < alpha * rowmax)) {
            kp = imax;  // 1x1 pivot A(imax,imax)
            done = true;
          } else if (p == jmax || rowmax <= colmax) {
            kp = imax;  // 2x2 pivot of rows/columns p and imax
            kstep = 2;
            done = true;
          } else {
            p = imax;
            colmax = rowmax;
            imax = jmax;
          }
        }
      }

      // First interchange (2x2 pivot only): rows and columns k and p.
      if (kstep == 2 && p != k) {
        for (int i = p + 1; i < n; ++i) std::swap(at(i, k), at(i, p));
        for (int t = k + 1; t < p; ++t) std::swap(at(t, k), at(p, t));
        std::swap(at(k, k), at(p, p));
        for (int c = 0; c < k; ++c) std::swap(at(k, c), at(p, c));
      }
      // Second interchange: rows and columns kk and kp.
      const int kk = k + kstep - 1;
      if (kp != kk) {
        for (int i = kp + 1; i < n; ++i) std::swap(at(i, kk), at(i, kp));
        if (kk < n - 1) {
          for (int t = kk + 1; t < kp; ++t) std::swap(at(t, kk), at(kp, t));
        }
        std::swap(at(kk, kk), at(kp, kp));
        if (kstep == 2) std::swap(at(k + 1, k), at(kp, k));
        for (int c = 0; c < k; ++c) std::swap(at(kk, c), at(kp, c));
      }

      if (kstep == 1) {
        // W(k) = L(k) D(k): A := A - L(k) D(k) L(k)^T = A - W(k) (1/D(k)) W(k)^T.
        if (k < n - 1) {
          double* column = &at(k + 1, k);
          double* trailing = &at(k + 1, k + 1);
          const int count = n - k - 1;
          if (std::abs(at(k, k)) >= sfmin) {
            const double d11 = 1.0 / at(k, k);
            symmetric_rank1_lower(count, -d11, column, trailing, lda);
            if (d11 != 1.0) {  // DSCAL(N-K, D11, A(K+1,K), 1)
              for (int i = 0; i < count; ++i) column[i] = d11 * column[i];
            }
          } else {
            const double d11 = at(k, k);
            for (int i = 0; i < count; ++i) column[i] = column[i] / d11;
            symmetric_rank1_lower(count, -d11, column, trailing, lda);
          }
          e[k] = 0.0;
        }
      } else {
        // A := A - (L(k) L(k+1)) D(k) (L(k) L(k+1))^T with the 2x2 pivot D(k).
        if (k < n - 2) {
          const double d21 = at(k + 1, k);
          const double d11 = at(k + 1, k + 1) / d21;
          const double d22 = at(k, k) / d21;
          const double t = 1.0 / (d11 * d22 - 1.0);
          // quotient0(i) = A(i,k) / D21 and quotient1(i) = A(i,k+1) / D21 are the same for
          // every column j; rows i >= j of columns k, k+1 are still the originals when column j
          // is updated, so dividing once per row gives the same values as dividing per element.
          // A column j with A(j,k) = A(j,k+1) = 0 gets wk = wkp1 = 0: it would subtract exact
          // zeros (a KKT stage's slacks, say, meet neither pivot row), so it is left as it is.
          const auto skipped = [&](int j) { return at(j, k) == 0.0 && at(j, k + 1) == 0.0; };
          const auto update = [&](const auto& quotient0, const auto& quotient1) {
            for (int j = k + 2; j < n; ++j) {
              if (skipped(j)) continue;
              const double wk = t * (d11 * at(j, k) - at(j, k + 1));
              const double wkp1 = t * (d22 * at(j, k + 1) - at(j, k));
              double* aj = &at(0, j);
              for (int i = j; i < n; ++i) aj[i] = aj[i] - quotient0(i) * wk - quotient1(i) * wkp1;
              at(j, k) = wk / d21;
              at(j, k + 1) = wkp1 / d21;
            }
          };
          const int rows = n - k - 2;
          if (rows <= kQuotientRows) {
            double q0[kQuotientRows];
            double q1[kQuotientRows];
            const int first = k + 2;
            for (int i = first; i < n; ++i) {
              q0[i - first] = at(i, k) / d21;
              q1[i - first] = at(i, k + 1) / d21;
            }
            update([&](int i) { return q0[i - first]; }, [&](int i) { return q1[i - first]; });
          } else {
            update([&](int i) { return at(i, k) / d21; },
                   [&](int i) { return at(i, k + 1) / d21; });
          }
        }
        e[k] = at(k + 1, k);
        e[k + 1] = 0.0;
        at(k + 1, k) = 0.0;
      }
    }
    if (kstep == 1) {
      ipiv[k] = kp + 1;
    } else {
      ipiv[k] = -(p + 1);
      ipiv[k + 1] = -(kp + 1);
    }
    k += kstep;
  }
  return info;
}

}  // namespace iceplan::kkt
