// Dense kernels for the small blocks of BlockTridiagonalLdlt (a stage holds 10 to 60 rows).
//
// At these sizes the reference BLAS spends much of its time outside the arithmetic (argument
// checks, LSAME calls, loop set-up), and a KKT factorization makes hundreds of such calls. These
// loops do the same arithmetic in the same order as reference BLAS 3.11 (dgemm, dtrsm, dsymm),
// so with the reference BLAS they give bit-identical results, and only the products the
// factorization needs (the lower triangle of a Schur update, say) are formed. Where reference
// BLAS forms a dot product (op(A) = A^T), the caller may pass A transposed (`At`): the same sums,
// still accumulated in index order, then run along contiguous memory, which the compiler can
// vectorize without reassociating anything.
//
// All matrices are column-major; `ld*` are leading dimensions. "Padded" means a leading
// dimension rounded up to kRows with zero rows below the matrix, so that the kernels run on
// whole groups of kRows rows.
#pragma once

#include <cstddef>

namespace iceplan::kkt::kernels {

constexpr int kRows = 4;
inline int padded(int m) { return (m + kRows - 1) / kRows * kRows; }

// Entry i of a compressed index set: `index` lists, in increasing order, the rows or columns a
// kernel works on (a coupling block's nonzero columns, say); nullptr means all of them, in order.
inline int at_index(const int* index, int i) { return index == nullptr ? i : index[i]; }

// kRows doubles as one GCC vector: one AVX register, two SSE2 registers on baseline x86-64.
// Element-wise arithmetic on it is the same IEEE arithmetic as on each double; it only stops
// the compiler from vectorizing these kernels across the wrong index.
typedef double Vec __attribute__((vector_size(kRows * sizeof(double))));

// By reference: a Vec returned by value would change the ABI between the AVX2 and baseline
// versions of a caller (GCC's -Wpsabi).
inline void load(Vec& v, const double* p) { __builtin_memcpy(&v, p, sizeof v); }

inline void store(double* p, const Vec& v) { __builtin_memcpy(p, &v, sizeof v); }

// Whether every lane of the vectors is zero (a NaN is not).
template <int groups>
inline bool all_zero(const Vec (&v)[groups]) {
  for (int g = 0; g < groups; ++g) {
    for (int q = 0; q < kRows; ++q) {
      if (v[g][q] != 0.0) return false;
    }
  }
  return true;
}

// Rows r0..r0 + groups * kRows - 1 of X := X L^{-T} (see below), x pointing at X(r0, 0).
// Left-looking and two columns at a time: column i of X is read and written once, and
// 2 * groups independent accumulators hide the add latency. Column k takes part only once it
// is known to be nonzero in these rows: `nonzero` (n entries of scratch) lists those columns.
template <int groups>
inline void unit_lower_solve_transposed_rows(int n, const double* l, int ldl, double* x, int ldx,
                                             int* nonzero) {
  int count = 0;
  int i = 0;
  for (; i + 1 < n; i += 2) {
    double* x0 = x + std::size_t(i) * ldx;
    double* x1 = x0 + ldx;
    Vec acc0[groups];
    Vec acc1[groups];
    for (int g = 0; g < groups; ++g) {
      load(acc0[g], x0 + g * kRows);
      load(acc1[g], x1 + g * kRows);
    }
    for (int t = 0; t < count; ++t) {
      const int k = nonzero[t];
      const double* xk = x + std::size_t(k) * ldx;
      const double l0 = l[i + std::size_t(k) * ldl];
      const double l1 = l[i + 1 + std::size_t(k) * ldl];
      for (int g = 0; g < groups; ++g) {
        Vec v;
        load(v, xk + g * kRows);
        acc0[g] -= l0 * v;
        acc1[g] -= l1 * v;
      }
    }
    const double l10 = l[i + 1 + std::size_t(i) * ldl];
    for (int g = 0; g < groups; ++g) {
      store(x0 + g * kRows, acc0[g]);
      acc1[g] -= l10 * acc0[g];
      store(x1 + g * kRows, acc1[g]);
    }
    if (!all_zero(acc0)) nonzero[count++] = i;
    if (!all_zero(acc1)) nonzero[count++] = i + 1;
  }
  if (i < n) {
    double* x0 = x + std::size_t(i) * ldx;
    Vec acc0[groups];
    for (int g = 0; g < groups; ++g) load(acc0[g], x0 + g * kRows);
    for (int t = 0; t < count; ++t) {
      const int k = nonzero[t];
      const double* xk = x + std::size_t(k) * ldx;
      const double l0 = l[i + std::size_t(k) * ldl];
      for (int g = 0; g < groups; ++g) {
        Vec v;
        load(v, xk + g * kRows);
        acc0[g] -= l0 * v;
      }
    }
    for (int g = 0; g < groups; ++g) store(x0 + g * kRows, acc0[g]);
  }
}

// X := X L^{-T}, i.e. (L^{-1} X^T)^T, X mp x n padded, L unit lower triangular n x n: each
// element gets the subtractions x_i -= L(i,k) x_k for k = 0..i-1 in that order, as in
// unit_lower_solve on X^T (dtrsm 'L','L','N','U'), but along rows of length mp instead of
// columns of length n - k. Reference BLAS skips a zero X^T(k,j); this skips x_k where it is
// zero in all kRows (or 2 kRows) rows of a group, and subtracts 0 * x_k where it is zero in
// some, which changes nothing for finite values. In a KKT stage a quarter of the x_k are zero
// (a slack's row of B_s, until a pivot mixes it in). `scratch` holds n ints.
inline void unit_lower_solve_transposed(int mp, int n, const double* l, int ldl, double* x, int ldx,
                                        int* scratch) {
  int r0 = 0;
  for (; r0 + 2 * kRows <= mp; r0 += 2 * kRows) {
    unit_lower_solve_transposed_rows<2>(n, l, ldl, x + r0, ldx, scratch);
  }
  if (r0 < mp) unit_lower_solve_transposed_rows<1>(n, l, ldl, x + r0, ldx, scratch);
}

// The lower triangle (diagonal included) of C := C - W^T Z, W and Z n x m, both given
// transposed and padded (Wt, Zt mp x n, mp = padded(m)). The Schur update of a block LDL^T,
// in tiles of kRows x kRows entries accumulated over p = 0..n-1 in order (the dot products of
// dgemm 'T','N'), so each tile's sums stay in registers. Writes nothing above the diagonal.
// With `index`, row/column i of the product is row/column index[i] of C (see at_index).
// With `terms`, p runs over terms[0..n-1] only (the rows of W and Z that are not zero).
inline void schur_lower_update_transposed(int m, int n, const double* wt, const double* zt, int ldt,
                                          double* c, int ldc, const int* index = nullptr,
                                          const int* terms = nullptr) {
  for (int i0 = 0; i0 < m; i0 += kRows) {
    const int rows = m - i0 < kRows ? m - i0 : kRows;
    for (int j0 = 0; j0 <= i0; j0 += kRows) {
      Vec acc[kRows] = {};  // acc[col]: rows i0.. of column j0 + col
      for (int term = 0; term < n; ++term) {
        const int p = at_index(terms, term);
        Vec w;
        load(w, wt + std::size_t(p) * ldt + i0);
        const double* z = zt + std::size_t(p) * ldt + j0;  // rows j0..j0+kRows-1 < ldt: padded
        for (int col = 0; col < kRows; ++col) acc[col] += w * z[col];
      }
      for (int col = 0; col < kRows && j0 + col < m; ++col) {
        double* cj = c + std::size_t(at_index(index, j0 + col)) * ldc;
        for (int q = 0; q < rows; ++q) {
          if (i0 + q >= j0 + col) {
            double& entry = cj[at_index(index, i0 + q)];
            entry = -acc[col][q] + entry;
          }
        }
      }
    }
  }
}

// Column j of X (mp rows, mp a multiple of kRows) -= f * column k. Helper of the transposed
// triangular solve below.
inline void column_axpy(int mp, double f, const double* __restrict xk, double* __restrict xj) {
  for (int r = 0; r < mp; r += kRows) {
    for (int q = 0; q < kRows; ++q) xj[r + q] -= f * xk[r + q];
  }
}

// unit_lower_solve_transposed without GCC vectors, for CPUs without AVX2 (where a Vec is two
// SSE2 halves that GCC keeps in memory): X := X L^{-T}, X mp x n padded, L unit lower triangular n
// x n: the same operations on each element, in the same order, as unit_lower_solve on X^T (dtrsm
// 'L','L','N','U'), but along rows of length mp instead of columns of length n - k. A zero
// L(i,k) is skipped (reference BLAS skips a zero X^T(k,j) instead: for finite values both
// subtract an exact zero, so the results are the same).
inline void unit_lower_solve_transposed_scalar(int mp, int n, const double* l, int ldl, double* x,
                                               int ldx) {
  for (int k = 0; k < n; ++k) {
    const double* lk = l + std::size_t(k) * ldl;
    const double* xk = x + std::size_t(k) * ldx;
    for (int i = k + 1; i < n; ++i) {
      if (lk[i] != 0.0) column_axpy(mp, lk[i], xk, x + std::size_t(i) * ldx);
    }
  }
}

// schur_lower_update_transposed without GCC vectors, for CPUs without AVX2: the lower
// triangle of C := C - W^T Z, W and Z n x m, both given transposed and padded (Wt, Zt mp x n, mp =
// padded(m)). The Schur update of a block LDL^T, in tiles of kRows x 2 entries accumulated over p =
// 0..n-1 in order (the dot products of dgemm 'T','N'), so each tile's 8 sums stay in registers.
// Writes nothing above the diagonal.
inline void schur_lower_update_transposed_scalar(int m, int n, const double* wt, const double* zt,
                                                 int ldt, double* c, int ldc,
                                                 const int* index = nullptr,
                                                 const int* terms = nullptr) {
  for (int i0 = 0; i0 < m; i0 += kRows) {
    for (int j0 = 0; j0 < m && j0 < i0 + kRows; j0 += 2) {
      double acc0[kRows] = {};
      double acc1[kRows] = {};
      for (int term = 0; term < n; ++term) {
        const int p = at_index(terms, term);
        const double* w = wt + std::size_t(p) * ldt + i0;
        const double z0 = zt[std::size_t(p) * ldt + j0];
        const double z1 = zt[std::size_t(p) * ldt + j0 + 1];  // row j0 + 1 < ldt: padded
        for (int q = 0; q < kRows; ++q) {
          acc0[q] += w[q] * z0;
          acc1[q] += w[q] * z1;
        }
      }
      const int rows = m - i0 < kRows ? m - i0 : kRows;
      double* c0 = c + std::size_t(at_index(index, j0)) * ldc;
      for (int q = 0; q < rows; ++q) {
        if (i0 + q >= j0) {
          double& entry = c0[at_index(index, i0 + q)];
          entry = -acc0[q] + entry;
        }
      }
      if (j0 + 1 < m) {
        double* c1 = c + std::size_t(at_index(index, j0 + 1)) * ldc;
        for (int q = 0; q < rows; ++q) {
          if (i0 + q >= j0 + 1) {
            double& entry = c1[at_index(index, i0 + q)];
            entry = -acc1[q] + entry;
          }
        }
      }
    }
  }
}

// B := L^{-1} B, L unit lower triangular n x n (dtrsm 'L','L','N','U', alpha = 1).
inline void unit_lower_solve(int n, int nrhs, const double* l, int ldl, double* b, int ldb) {
  for (int j = 0; j < nrhs; ++j) {
    double* bj = b + std::size_t(j) * ldb;
    for (int k = 0; k < n; ++k) {
      const double bk = bj[k];
      if (bk == 0.0) continue;
      const double* lk = l + std::size_t(k) * ldl;
      for (int i = k + 1; i < n; ++i) bj[i] -= bk * lk[i];
    }
  }
}

// B := L^{-T} B, L unit lower triangular n x n (dtrsm 'L','L','T','U', alpha = 1).
inline void unit_lower_transpose_solve(int n, int nrhs, const double* l, int ldl, double* b,
                                       int ldb) {
  for (int j = 0; j < nrhs; ++j) {
    double* bj = b + std::size_t(j) * ldb;
    for (int i = n - 1; i >= 0; --i) {
      const double* li = l + std::size_t(i) * ldl;
      double temp = bj[i];
      for (int k = i + 1; k < n; ++k) temp -= li[k] * bj[k];
      bj[i] = temp;
    }
  }
}

// C := C + alpha * A * B, A m x k, B k x n, alpha = +1 or -1 (dgemm 'N','N', beta = 1).
inline void gemm_nn(int m, int n, int k, double alpha, const double* __restrict a, int lda,
                    const double* __restrict b, int ldb, double* __restrict c, int ldc) {
  for (int j = 0; j < n; ++j) {
    double* cj = c + std::size_t(j) * ldc;
    const double* bj = b + std::size_t(j) * ldb;
    for (int p = 0; p < k; ++p) {
      const double temp = alpha * bj[p];
      const double* ap = a + std::size_t(p) * lda;
      for (int i = 0; i < m; ++i) cj[i] += temp * ap[i];
    }
  }
}

// Chunk of the scratch arrays below: kernels stay allocation-free and usable from const
// members; longer products go chunk by chunk, which changes no sum.
constexpr int kChunk = 128;

// C := C + alpha * A^T * B with A given transposed: At is m x k (At = A^T, A k x m), B k x n,
// alpha = +1 or -1 (dgemm 'T','N', beta = 1): each C(i,j) gets its dot product summed over
// p = 0..k-1 in order, as reference BLAS does, but for kChunk rows i at a time. With `index`,
// row i of the product is row index[i] of C.
inline void gemm_tn_transposed(int m, int n, int k, double alpha, const double* __restrict at,
                               int ldat, const double* __restrict b, int ldb, double* __restrict c,
                               int ldc, const int* index = nullptr) {
  double temp[kChunk];
  for (int j = 0; j < n; ++j) {
    const double* bj = b + std::size_t(j) * ldb;
    double* cj = c + std::size_t(j) * ldc;
    for (int i0 = 0; i0 < m; i0 += kChunk) {
      const int rows = m - i0 < kChunk ? m - i0 : kChunk;
      for (int i = 0; i < rows; ++i) temp[i] = 0.0;
      for (int p = 0; p < k; ++p) {
        const double bp = bj[p];
        const double* atp = at + std::size_t(p) * ldat + i0;
        for (int i = 0; i < rows; ++i) temp[i] += atp[i] * bp;
      }
      for (int i = 0; i < rows; ++i) {
        double& entry = cj[at_index(index, i0 + i)];
        entry = alpha * temp[i] + entry;
      }
    }
  }
}

// C := C + alpha * A * B with A given transposed: At is k x m (At = A^T, A m x k), B k x n,
// alpha = +1 or -1 (dgemm 'N','N', beta = 1): each C(i,j) gets alpha * B(p,j) * A(i,p) added
// for p = 0..k-1 in order, as reference BLAS does, running along column i of At. With `index`,
// row p of the product's B is row index[p] of b.
inline void gemm_nn_transposed(int m, int n, int k, double alpha, const double* __restrict at,
                               int ldat, const double* __restrict b, int ldb, double* __restrict c,
                               int ldc, const int* index = nullptr) {
  double temp[kChunk];
  for (int j = 0; j < n; ++j) {
    const double* bj = b + std::size_t(j) * ldb;
    double* cj = c + std::size_t(j) * ldc;
    for (int p0 = 0; p0 < k; p0 += kChunk) {
      const int count = k - p0 < kChunk ? k - p0 : kChunk;
      for (int p = 0; p < count; ++p) temp[p] = alpha * bj[at_index(index, p0 + p)];
      for (int i = 0; i < m; ++i) {
        const double* ati = at + std::size_t(i) * ldat + p0;
        double sum = cj[i];
        for (int p = 0; p < count; ++p) sum += temp[p] * ati[p];
        cj[i] = sum;
      }
    }
  }
}

// C := C + alpha * A^T * B, A k x m, B k x n, alpha = +1 or -1 (dgemm 'T','N', beta = 1), as
// dot products: for a single column, where transposing A would cost as much as the product.
inline void gemm_tn(int m, int n, int k, double alpha, const double* __restrict a, int lda,
                    const double* __restrict b, int ldb, double* __restrict c, int ldc) {
  for (int j = 0; j < n; ++j) {
    const double* bj = b + std::size_t(j) * ldb;
    double* cj = c + std::size_t(j) * ldc;
    for (int i = 0; i < m; ++i) {
      const double* ai = a + std::size_t(i) * lda;
      double temp = 0.0;
      for (int p = 0; p < k; ++p) temp += ai[p] * bj[p];
      cj[i] = alpha * temp + cj[i];
    }
  }
}

// C := A * B, A symmetric n x n of which only the lower triangle is read, B n x nrhs
// (dsymm 'L','L', alpha = 1, beta = 0).
inline void symm_lower(int n, int nrhs, const double* __restrict a, int lda,
                       const double* __restrict b, int ldb, double* __restrict c, int ldc) {
  for (int j = 0; j < nrhs; ++j) {
    const double* bj = b + std::size_t(j) * ldb;
    double* cj = c + std::size_t(j) * ldc;
    for (int i = n - 1; i >= 0; --i) {
      const double* ai = a + std::size_t(i) * lda;
      const double temp1 = bj[i];
      double temp2 = 0.0;
      for (int k = i + 1; k < n; ++k) {
        cj[k] += temp1 * ai[k];
        temp2 += bj[k] * ai[k];
      }
      cj[i] = temp1 * ai[i] + temp2;
    }
  }
}

// At := (P A)^T, padded: column k of At (ldat >= m rows) is row rows[k] of A (m columns,
// leading dimension lda), followed by ldat - m zeros; k = 0..count-1. A transpose and a row
// permutation in one pass, writing along At's columns. With `columns`, A's m columns are the
// columns columns[0..m-1] of a.
inline void gather_rows_transposed(int count, const int* rows, int m, const double* __restrict a,
                                   int lda, double* __restrict at, int ldat,
                                   const int* columns = nullptr) {
  for (int k = 0; k < count; ++k) {
    const double* row = a + rows[k];
    double* column = at + std::size_t(k) * ldat;
    for (int c = 0; c < m; ++c) column[c] = row[std::size_t(at_index(columns, c)) * lda];
    for (int c = m; c < ldat; ++c) column[c] = 0.0;
  }
}

}  // namespace iceplan::kkt::kernels
