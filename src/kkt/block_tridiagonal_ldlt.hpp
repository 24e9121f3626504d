// Block LDL^T factorization of symmetric (indefinite) block-tridiagonal matrices, such as the
// KKT systems of a direct-collocation NLP ordered stage by stage.
//
//   K = [ A_0    B_0                      ]
//       [ B_0^T  A_1    B_1               ]
//       [        B_1^T  A_2   ...         ]
//       [               ...   A_{S-1}     ]
//
// is factored as K = L D L^T with D = blockdiag(D_s), D_0 = A_0,
// D_{s+1} = A_{s+1} - B_s^T D_s^{-1} B_s and L_{s+1,s} = B_s^T D_s^{-1}. Each D_s is factored
// by LAPACK's dsytrf_rk algorithm (bounded Bunch-Kaufman / rook pivoting; kkt/rook_ldlt.hpp
// does the same operations without the LAPACK call overhead) as D_s = P L Delta L^T P^T. By
// Haynsworth's inertia additivity the inertia of K is the sum of the inertias of the D_s, which
// are read exactly off the 1x1/2x2 pivots in Delta.
//
// Pivoting happens only inside a stage. A nonsingular K whose Schur complement D_s is singular
// (e.g. K = [0 1; 1 0] split into two 1x1 stages) is therefore reported as singular: factor()
// returns false. It never returns true together with a wrong inertia for that reason. For KKT
// systems this means: put every constraint into the stage of the LAST variable it involves
// (a defect linking stages s and s+1 belongs to stage s+1), so that each leading block
// [stages 0..s] is itself a well-posed KKT matrix.
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

namespace iceplan::kkt {

class BlockTridiagonalLdlt {
 public:
  // Stage s has stage_sizes[s] >= 0 rows. Sizes may differ; a size-0 stage decouples its
  // neighbours. All memory is allocated here.
  explicit BlockTridiagonalLdlt(std::vector<int> stage_sizes);

  int num_stages() const { return static_cast<int>(sizes_.size()); }
  int stage_size(int s) const { return sizes_[s]; }
  int stage_offset(int s) const { return offsets_[s]; }
  int dimension() const { return dim_; }

  // Column-major n_s x n_s block with leading dimension n_s. Only the LOWER triangle (including
  // the diagonal) is read; the strict upper triangle is ignored, so filling both is fine.
  double* diagonal_block(int s) { return a_.data() + a_off_[s]; }
  const double* diagonal_block(int s) const { return a_.data() + a_off_[s]; }
  // Column-major n_s x n_{s+1} block (leading dimension n_s), for s = 0..S-2: rows of stage s,
  // columns of stage s+1. Returns nullptr for s = S-1.
  double* coupling_block(int s);
  const double* coupling_block(int s) const;

  // Zeroes all caller blocks. Does not invalidate a previous factorization.
  void set_zero();

  // Declares the entries of K that can ever be nonzero: entry q is (rows[q], columns[q]) of K in
  // stage order, in either triangle, repeats allowed. Every later factor() then reads only these
  // entries of the caller blocks instead of scanning every block for its nonzeros, so the caller
  // must keep all other entries zero (a KKT system's structure is fixed while its values change).
  // The results are bit for bit those of factor() without a pattern. Throws
  // std::invalid_argument for an entry outside the diagonal and coupling blocks.
  void set_pattern(const std::vector<int>& rows, const std::vector<int>& columns);
  bool has_pattern() const { return has_pattern_; }

  // Factors the matrix currently stored in the caller blocks; they are NOT modified (the
  // factorization lives in separate storage), so multiply()/residual() see the original matrix.
  // Returns false if some pivot is singular: an exact zero column, or a 1x1 pivot or an
  // eigenvalue of a 2x2 pivot block has magnitude <= pivot_threshold() =
  // min(pivot_tolerance() * scale(), max_pivot_threshold()), scale being the max abs entry of K.
  // After a false return the factorization must not be used for solve(); see zero_eigenvalues() for
  // what the inertia counts mean then. Allocation-free.
  bool factor();

  bool factored() const { return factored_; }

  // Inertia. After a successful factor(): exact counts with zero_eigenvalues() == 0.
  // After a failed factor(): positive/negative count the nonsingular pivots of stages
  // 0..failed_stage(), and zero_eigenvalues() = dimension() - positive - negative (> 0), i.e. the
  // singular pivots of failed_stage() plus all later rows, whose inertia was not determined.
  int negative_eigenvalues() const { return num_neg_; }
  int positive_eigenvalues() const { return num_pos_; }
  int zero_eigenvalues() const { return dim_ - num_neg_ - num_pos_; }
  // Stage at which the last factor() stopped, or -1 if it succeeded.
  int failed_stage() const { return failed_stage_; }

  // Max abs entry of K seen by the last factor(), and the growth max|D_s| / scale of the Schur
  // complements. Large growth (say > 1e8) means the stage-restricted pivoting was poor and the
  // solution should be refined (see solve_refined()).
  double scale() const { return scale_; }
  double growth() const { return growth_; }

  // Relative threshold for declaring a pivot singular. Default 1e-14 (see .cpp for why).
  void set_pivot_tolerance(double tol) { pivot_tolerance_ = tol; }
  double pivot_tolerance() const { return pivot_tolerance_; }
  // An absolute ceiling on the singularity threshold (default +inf: none). max|K| grows with
  // barrier terms and with Ipopt's delta_x while a KKT system's constraint pivots shrink with
  // them, so a threshold relative to max|K| alone can exceed every delta_c Ipopt regularises
  // with; KktSolver keeps the threshold below Ipopt's smallest delta_c with this.
  void set_max_pivot_threshold(double threshold) { max_pivot_threshold_ = threshold; }
  double max_pivot_threshold() const { return max_pivot_threshold_; }
  // The threshold the last factor() used (NaN when K had a non-finite entry).
  double pivot_threshold() const { return threshold_; }
  // Multiplies the tolerance by 100 (capped at 1e-6); returns false if already at the cap.
  // Mirrors Ipopt's SparseSymLinearSolverInterface::IncreaseQuality(): a stricter singularity
  // test makes Ipopt regularize (delta_c) instead of trusting a nearly singular factorization.
  bool increase_quality();

  // Solves K x = b in place for nrhs right-hand sides, column-major with leading dimension
  // dimension(). Requires a successful factor(). Allocation-free, thread-compatible (const).
  void solve(double* rhs, int nrhs) const;

  // y = K x with the original (unfactored) blocks, nrhs columns, leading dimension dimension().
  void multiply(const double* x, double* y, int nrhs = 1) const;
  // r = b - K x; returns max |r_ij|, or NaN if some r_ij is not finite.
  double residual(const double* x, const double* b, double* r, int nrhs = 1) const;

  // x = K^{-1} b followed by up to max_steps iterative-refinement steps, stopping once
  // max|b - K x| <= rel_tol * (scale() * max|x| + max|b|). `work` must hold dimension()*nrhs
  // doubles. Returns that final relative residual. x and b must not alias. Requires a successful
  // factor() of the blocks as they are now: the residuals skip what factor() found zero in B_s.
  double solve_refined(const double* b, double* x, double* work, int nrhs = 1, int max_steps = 3,
                       double rel_tol = 1e-14) const;

 private:
  // Adds the inertia of the factored stage s; returns false on a singular pivot.
  bool accumulate_inertia(int s, double threshold);
  // rhs rows of stage s := Delta_s^{-1} rhs (the block-diagonal part of the stage factor).
  void apply_delta_inverse(int s, double* rhs, int ld, int nrhs) const;
  // The same on rows of X given as the columns of Xt (ldt rows).
  void apply_delta_inverse_transposed(int s, double* xt, int ldt) const;
  // rhs := L_s^{-1} P_s^T rhs  and its transpose-inverse  rhs := P_s L_s^{-T} rhs.
  void apply_lower_inverse(int s, double* rhs, int ld, int nrhs) const;
  void apply_lower_transpose_inverse(int s, double* rhs, int ld, int nrhs) const;
  // y = K x; with factored_pattern, only on the nonzero entries of the A_s and rows and columns
  // of the B_s that the last factor() listed (the same result while the blocks are those it
  // factored).
  void product(const double* x, double* y, int nrhs, bool factored_pattern) const;
  void product_factored_pattern(const double* x, double* y, int nrhs) const;
  double residual(const double* x, const double* b, double* r, int nrhs,
                  bool factored_pattern) const;

  std::vector<int> sizes_;
  std::vector<int> offsets_;        // row offset of stage s in K, size S+1
  std::vector<std::size_t> a_off_;  // offset of A_s / D_s in a_ / d_
  std::vector<std::size_t> b_off_;  // offset of B_s in b_
  int dim_ = 0;

  std::vector<double> a_;   // caller diagonal blocks (original)
  std::vector<double> b_;   // caller coupling blocks (original)
  std::vector<double> d_;   // factored Schur complements D_s (L and diag(Delta))
  std::vector<double> e_;   // off-diagonals of the 2x2 blocks of Delta; stage s at offsets_[s]
  std::vector<int> ipiv_;   // pivots; stage s starts at offsets_[s]
  std::vector<double> zt_;  // Z_s^T = (Delta_s^{-1} L_s^{-1} P_s^T B_s)^T, c x n, c padded
  std::vector<std::size_t> zt_off_;  // offset of Z_s^T in zt_
  std::vector<double> wt_;           // scratch for W_s^T = (L_s^{-1} P_s^T B_s)^T, padded
  std::vector<int> row_order_;       // scratch: the rows of B_s in the order of P_s^T B_s
  std::vector<int> row_scratch_;     // scratch: the transposed solve's nonzero rows of W_s,
                                     // then the rows p with W_p and Z_p both nonzero
  // B_s's columns that the last factor() found not all zero: coupled_count_[s] of them, listed
  // from coupled_columns_[offsets_[s + 1]] on, increasing; its nonzero rows lie in
  // [coupled_row_begin_[s], coupled_row_end_[s]). Z_s^T holds only those columns' rows.
  std::vector<int> coupled_columns_;
  std::vector<int> coupled_count_;
  std::vector<int> coupled_row_begin_;
  std::vector<int> coupled_row_end_;
  // The nonzero entries of each A_s's lower triangle as the last factor() found them, packed by
  // column (stage s's column starts from packed_start_[offsets_[s] + s] on, its rows and values
  // from packed_off_[s] on): the refinement residual's product.
  std::vector<std::size_t> packed_off_;
  std::vector<int> packed_start_;
  std::vector<int> packed_rows_;
  std::vector<double> packed_values_;
  // set_pattern()'s entries, by column with increasing rows: A_s's lower triangle (stage s's
  // column j from pattern_a_start_[offsets_[s] + s + j] on) and B_s (its column j from
  // pattern_b_start_[offsets_[s + 1] + s + j] on), as indices into pattern_a_rows_ and
  // pattern_b_rows_.
  std::vector<int> pattern_a_start_;
  std::vector<int> pattern_a_rows_;
  std::vector<int> pattern_b_start_;
  std::vector<int> pattern_b_rows_;
  bool has_pattern_ = false;

  double pivot_tolerance_ = 1e-14;
  double max_pivot_threshold_ = std::numeric_limits<double>::infinity();
  double threshold_ = 0.0;
  double scale_ = 0.0;
  double growth_ = 0.0;
  int num_neg_ = 0;
  int num_pos_ = 0;
  int failed_stage_ = -1;
  bool factored_ = false;
};

}  // namespace iceplan::kkt
