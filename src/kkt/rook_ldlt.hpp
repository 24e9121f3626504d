// LDL^T of one dense symmetric (indefinite) stage block with bounded Bunch-Kaufman ("rook")
// pivoting: LAPACK 3.11's dsytf2_rk for the lower triangle, operation for operation.
//
// It replaces the dsytrf_rk call of BlockTridiagonalLdlt: for blocks below LAPACK's block size
// (64) dsytrf_rk is exactly dsytf2_rk, but at a stage's size (10 to 60 rows) most of its time
// went into ILAENV, LSAME and the BLAS-2 calls (idamax, dsyr, dswap, dscal) rather than into
// the arithmetic. The same pivots, the same multipliers and the same rounding, so the results
// are those of reference LAPACK bit for bit.
#pragma once

namespace iceplan::kkt {

// Factors the n x n lower triangle of `a` (column-major, leading dimension lda) in place as
// P L D L^T P^T, in dsytrf_rk's output format with uplo = 'L': L's strict lower triangle and
// D's diagonal in `a`, D's subdiagonal (of its 2x2 blocks) in e[0..n-1], the interchanges in
// ipiv[0..n-1] (1-based LAPACK convention: ipiv[k] > 0 a 1x1 pivot, row k swapped with
// ipiv[k] - 1; ipiv[k] = ipiv[k+1] < 0 ... a 2x2 pivot). Returns LAPACK's INFO: 0, or k + 1
// for the first column k found exactly zero (the factorization is completed regardless).
int rook_ldlt_lower(int n, double* a, int lda, double* e, int* ipiv);

}  // namespace iceplan::kkt
