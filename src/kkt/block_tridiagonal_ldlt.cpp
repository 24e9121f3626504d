#include "kkt/block_tridiagonal_ldlt.hpp"

#include "kkt/rook_ldlt.hpp"
#include "kkt/small_kernels.hpp"
#include "kkt/vector_clones.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <utility>

namespace iceplan::kkt {
namespace {

// |v| by its IEEE-754 bits. For non-negative doubles the integer order is the numeric order,
// and every infinity or NaN lies at or above the bits of +inf, so a single integer max gives
// both the largest |v_i| and whether some v_i is not finite. Unlike a floating-point max that
// has to keep NaNs, it compiles to branch-free (and, with SSE4.2 or later, vector) code.
using AbsBits = std::int64_t;
constexpr AbsBits kInfinityBits = 0x7ff0'0000'0000'0000;

inline AbsBits abs_bits(double v) {
  return std::bit_cast<AbsBits>(v) & AbsBits{0x7fff'ffff'ffff'ffff};
}

// The largest |v_i| given max abs_bits, or NaN when some v_i is not finite, so that a NaN or
// infinite entry of a matrix, residual or solution fails every "<= tolerance" test.
inline double max_abs_from_bits(AbsBits largest) {
  return largest < kInfinityBits ? std::bit_cast<double>(largest)
                                 : std::numeric_limits<double>::quiet_NaN();
}

// abs_bits of kRows doubles at once; kept as the lane-wise max of groups.
typedef AbsBits BitsVec __attribute__((vector_size(kernels::kRows * sizeof(AbsBits))));

inline void max_bits(BitsVec& largest, const double* p, const BitsVec& keep) {
  kernels::Vec v;
  kernels::load(v, p);
  BitsVec bits;
  __builtin_memcpy(&bits, &v, sizeof bits);
  bits &= keep & AbsBits{0x7fff'ffff'ffff'ffff};
  largest = bits > largest ? bits : largest;
}

inline AbsBits lane_max(const BitsVec& v) {
  AbsBits m = v[0];
  for (int q = 1; q < kernels::kRows; ++q) m = std::max(m, v[q]);
  return m;
}

constexpr BitsVec kKeepAll = {-1, -1, -1, -1};
constexpr BitsVec kLane = {0, 1, 2, 3};
static_assert(kernels::kRows == 4);

ICEPLAN_KKT_VECTOR_CLONES double MaxAbs(const double* v, std::size_t n) {
  constexpr std::size_t kGroup = kernels::kRows;
  AbsBits largest = 0;
  std::size_t i = 0;
  if (wide_vectors()) {
    BitsVec largest0 = {};
    BitsVec largest1 = {};  // two accumulators: the compare/blend latency is the bound
    for (; i + 2 * kGroup <= n; i += 2 * kGroup) {
      max_bits(largest0, v + i, kKeepAll);
      max_bits(largest1, v + i + kGroup, kKeepAll);
    }
    largest = std::max(lane_max(largest0), lane_max(largest1));
  }
  for (; i < n; ++i) largest = std::max(largest, abs_bits(v[i]));
  return max_abs_from_bits(largest);
}

// Largest abs_bits of rows j..n-1 of a column (and, with copy, copies those rows into `to`):
// whole groups of kRows from row j rounded down, masked below row j, then the last rows one by
// one. A group may copy rows above j too, the same entries to the same places: the blocks'
// strict upper triangles are never read.
template <bool copy>
inline AbsBits column_max_bits(const double* column, double* to, int j, int n) {
  AbsBits m = 0;
  int g = j;
  if (wide_vectors()) {
    BitsVec largest = {};
    for (g = j & ~(kernels::kRows - 1); g + kernels::kRows <= n; g += kernels::kRows) {
      const BitsVec lane = kLane + g;
      max_bits(largest, column + g, lane >= j);
      if constexpr (copy) __builtin_memcpy(to + g, column + g, kernels::kRows * sizeof(double));
    }
    m = lane_max(largest);
  }
  for (int i = std::max(g, j); i < n; ++i) {
    m = std::max(m, abs_bits(column[i]));
    if constexpr (copy) to[i] = column[i];
  }
  return m;
}

// The same over the lower triangle of an n x n block.
ICEPLAN_KKT_VECTOR_CLONES double MaxAbsLower(const double* a, int n) {
  AbsBits largest = 0;
  for (int j = 0; j < n; ++j) {
    largest = std::max(largest, column_max_bits<false>(a + std::size_t(j) * n, nullptr, j, n));
  }
  return max_abs_from_bits(largest);
}

// MaxAbs over the n x m coupling block b, which also lists its columns that are not all zero
// (a NaN counts as nonzero) in `columns`, their number in `count`, and the rows [row_begin,
// row_end) outside which those columns are zero. Only those rows and columns of B_s reach the
// Schur update and the products: the rest adds exact zeros (stage s's constraint rows and stage
// s+1's slacks, for instance, meet no variable of the other stage).
ICEPLAN_KKT_VECTOR_CLONES double CouplingMaxAbs(const double* b, int n, int m, int* columns,
                                                int& count, int& row_begin, int& row_end) {
  AbsBits largest = 0;
  count = 0;
  row_begin = n;
  row_end = 0;
  for (int j = 0; j < m; ++j) {
    const double* column = b + std::size_t(j) * n;
    const AbsBits bits = column_max_bits<false>(column, nullptr, 0, n);
    largest = std::max(largest, bits);
    if (bits == 0) continue;
    columns[count++] = j;
    int first = 0;
    while (abs_bits(column[first]) == 0) ++first;
    int last = n - 1;
    while (abs_bits(column[last]) == 0) --last;
    row_begin = std::min(row_begin, first);
    row_end = std::max(row_end, last + 1);
  }
  return max_abs_from_bits(largest);
}

// MaxAbsLower(a, n) while copying that lower triangle into d, one pass over the block, which
// also packs the lower triangle's entries that are not zero (a NaN counts as nonzero), column by
// column: column j's rows and values from start[j] to start[j + 1]. A stage block of a KKT
// matrix is mostly zeros (with three UAVs on F06, 775 of 5671 entries).
ICEPLAN_KKT_VECTOR_CLONES double CopyPackLowerMaxAbs(const double* __restrict a,
                                                     double* __restrict d, int n, int* start,
                                                     int* rows, double* values) {
  AbsBits largest = 0;
  int count = 0;
  for (int j = 0; j < n; ++j) {
    const std::size_t column = std::size_t(j) * n;
    largest = std::max(largest, column_max_bits<true>(a + column, d + column, j, n));
    start[j] = count;
    for (int i = j; i < n; ++i) {
      const double v = a[column + i];
      rows[count] = i;
      values[count] = v;
      count += abs_bits(v) != 0;
    }
  }
  start[n] = count;
  return max_abs_from_bits(largest);
}

// CouplingMaxAbs when only the entries that `start` and `rows` list (by column, rows
// increasing) can be nonzero: the same results from those entries alone.
double PatternCouplingMaxAbs(const double* b, int n, int m, const int* start, const int* rows,
                             int* columns, int& count, int& row_begin, int& row_end) {
  AbsBits largest = 0;
  count = 0;
  row_begin = n;
  row_end = 0;
  for (int j = 0; j < m; ++j) {
    const double* column = b + std::size_t(j) * n;
    AbsBits bits = 0;
    int first = -1;
    int last = -1;
    for (int p = start[j]; p < start[j + 1]; ++p) {
      const AbsBits v = abs_bits(column[rows[p]]);
      if (v == 0) continue;
      if (first < 0) first = rows[p];
      last = rows[p];
      bits = std::max(bits, v);
    }
    largest = std::max(largest, bits);
    if (bits == 0) continue;
    columns[count++] = j;
    row_begin = std::min(row_begin, first);
    row_end = std::max(row_end, last + 1);
  }
  return max_abs_from_bits(largest);
}

// CopyPackLowerMaxAbs when only the listed entries of a's lower triangle can be nonzero: d's
// lower triangle is zeroed and those entries copied, which reads a few cache lines of `a`
// instead of all of them, and the packing keeps the same entries in the same order.
double PatternCopyPackLowerMaxAbs(const double* __restrict a, double* __restrict d, int n,
                                  const int* pattern_start, const int* pattern_rows, int* start,
                                  int* rows, double* values) {
  AbsBits largest = 0;
  int count = 0;
  for (int j = 0; j < n; ++j) {
    const std::size_t column = std::size_t(j) * n;
    std::fill(d + column + j, d + column + n, 0.0);
    start[j] = count;
    for (int p = pattern_start[j]; p < pattern_start[j + 1]; ++p) {
      const int i = pattern_rows[p];
      const double v = a[column + i];
      d[column + i] = v;
      const AbsBits bits = abs_bits(v);
      largest = std::max(largest, bits);
      rows[count] = i;
      values[count] = v;
      count += bits != 0;
    }
  }
  start[n] = count;
  return max_abs_from_bits(largest);
}

// y_j := A x_j for the symmetric A whose lower triangle is packed as above, with the operations
// of kernels::symm_lower in its order, less the terms with a zero entry of A (exact zeros).
void PackedSymmLower(int n, int nrhs, const int* start, const int* rows, const double* values,
                     const double* __restrict x, int ldx, double* __restrict y, int ldy) {
  for (int j = 0; j < nrhs; ++j) {
    const double* xj = x + std::size_t(j) * ldx;
    double* yj = y + std::size_t(j) * ldy;
    for (int i = n - 1; i >= 0; --i) {
      const double temp1 = xj[i];
      double temp2 = 0.0;
      int p = start[i];
      const int end = start[i + 1];
      const bool diagonal = p < end && rows[p] == i;
      const double aii = diagonal ? values[p++] : 0.0;
      for (; p < end; ++p) {
        yj[rows[p]] += temp1 * values[p];
        temp2 += xj[rows[p]] * values[p];
      }
      yj[i] = diagonal ? temp1 * aii + temp2 : temp2;
    }
  }
}

// Whether the n doubles from v on are all zero (a NaN is not).
inline bool AllZero(const double* v, int n) {
  AbsBits any = 0;
  for (int i = 0; i < n; ++i) any |= abs_bits(v[i]);
  return any == 0;
}

// max(a, b) that keeps a NaN of either.
double MaxKeepNaN(double a, double b) {
  return (std::isnan(a) || std::isnan(b)) ? a + b : std::max(a, b);
}

}  // namespace

BlockTridiagonalLdlt::BlockTridiagonalLdlt(std::vector<int> stage_sizes)
    : sizes_(std::move(stage_sizes)) {
  const int S = num_stages();
  offsets_.assign(S + 1, 0);
  a_off_.assign(S + 1, 0);
  b_off_.assign(S + 1, 0);
  for (int s = 0; s < S; ++s) {
    const int n = sizes_[s];
    if (n < 0) throw std::invalid_argument("BlockTridiagonalLdlt: negative stage size");
    const std::size_t next = (s + 1 < S) ? std::size_t(sizes_[s + 1]) : 0;
    offsets_[s + 1] = offsets_[s] + n;
    a_off_[s + 1] = a_off_[s] + std::size_t(n) * n;
    b_off_[s + 1] = b_off_[s] + std::size_t(n) * next;
  }
  dim_ = offsets_[S];
  a_.assign(a_off_[S], 0.0);
  b_.assign(b_off_[S], 0.0);
  d_.assign(a_off_[S], 0.0);
  e_.assign(std::max(dim_, 1), 0.0);
  ipiv_.assign(std::max(dim_, 1), 0);
  // Z_s^T and the scratch W_s^T, c x n with c <= m padded (zero rows below): room for every column.
  zt_off_.assign(S + 1, 0);
  std::size_t max_coupling = 0;
  for (int s = 0; s < S; ++s) {
    const std::size_t next = (s + 1 < S) ? std::size_t(kernels::padded(sizes_[s + 1])) : 0;
    zt_off_[s + 1] = zt_off_[s] + next * std::size_t(sizes_[s]);
    max_coupling = std::max(max_coupling, zt_off_[s + 1] - zt_off_[s]);
  }
  zt_.assign(zt_off_[S], 0.0);
  coupled_columns_.assign(std::max(dim_, 1), 0);
  coupled_count_.assign(S, 0);
  coupled_row_begin_.assign(S, 0);
  coupled_row_end_.assign(S, 0);
  packed_off_.assign(S + 1, 0);
  for (int s = 0; s < S; ++s) {
    packed_off_[s + 1] = packed_off_[s] + std::size_t(sizes_[s]) * (sizes_[s] + 1) / 2;
  }
  packed_start_.assign(dim_ + S, 0);
  packed_rows_.assign(packed_off_[S], 0);
  packed_values_.assign(packed_off_[S], 0.0);
  wt_.assign(max_coupling, 0.0);
  row_order_.assign(
      sizes_.empty() ? 1 : std::size_t(*std::max_element(sizes_.begin(), sizes_.end())) + 1, 0);
  row_scratch_.assign(row_order_.size(), 0);
}

double* BlockTridiagonalLdlt::coupling_block(int s) {
  return (s + 1 < num_stages()) ? b_.data() + b_off_[s] : nullptr;
}

const double* BlockTridiagonalLdlt::coupling_block(int s) const {
  return (s + 1 < num_stages()) ? b_.data() + b_off_[s] : nullptr;
}

void BlockTridiagonalLdlt::set_zero() {
  std::fill(a_.begin(), a_.end(), 0.0);
  std::fill(b_.begin(), b_.end(), 0.0);
}

void BlockTridiagonalLdlt::set_pattern(const std::vector<int>& rows,
                                       const std::vector<int>& columns) {
  if (rows.size() != columns.size()) {
    throw std::invalid_argument("BlockTridiagonalLdlt::set_pattern: rows and columns differ");
  }
  const int S = num_stages();
  const auto stage_of = [this](int index) {
    if (index < 0 || index >= dim_) {
      throw std::invalid_argument("BlockTridiagonalLdlt::set_pattern: index out of range");
    }
    return static_cast<int>(std::upper_bound(offsets_.begin(), offsets_.end(), index) -
                            offsets_.begin()) -
           1;
  };
  // Marks first, so that each column's rows come out increasing and once each.
  std::vector<char> in_a(a_off_[S], 0), in_b(b_off_[S], 0);
  for (std::size_t q = 0; q < rows.size(); ++q) {
    int r = rows[q];
    int c = columns[q];
    int sr = stage_of(r);
    int sc = stage_of(c);
    if (sr > sc || (sr == sc && r < c)) {
      std::swap(r, c);
      std::swap(sr, sc);
    }
    const int i = r - offsets_[sr];
    const int j = c - offsets_[sc];
    if (sr == sc) {
      in_a[a_off_[sr] + std::size_t(j) * sizes_[sr] + i] = 1;
    } else if (sc == sr + 1) {
      in_b[b_off_[sr] + std::size_t(j) * sizes_[sr] + i] = 1;
    } else {
      throw std::invalid_argument(
          "BlockTridiagonalLdlt::set_pattern: entry outside the block-tridiagonal band");
    }
  }
  pattern_a_start_.assign(dim_ + S, 0);
  pattern_a_rows_.clear();
  pattern_b_start_.assign(dim_ + S, 0);
  pattern_b_rows_.clear();
  for (int s = 0; s < S; ++s) {
    const int n = sizes_[s];
    int* start = pattern_a_start_.data() + offsets_[s] + s;
    for (int j = 0; j < n; ++j) {
      start[j] = static_cast<int>(pattern_a_rows_.size());
      for (int i = j; i < n; ++i) {
        if (in_a[a_off_[s] + std::size_t(j) * n + i]) pattern_a_rows_.push_back(i);
      }
    }
    start[n] = static_cast<int>(pattern_a_rows_.size());
    if (s + 1 == S) continue;
    const int m = sizes_[s + 1];
    int* b_start = pattern_b_start_.data() + offsets_[s + 1] + s;
    for (int j = 0; j < m; ++j) {
      b_start[j] = static_cast<int>(pattern_b_rows_.size());
      for (int i = 0; i < n; ++i) {
        if (in_b[b_off_[s] + std::size_t(j) * n + i]) pattern_b_rows_.push_back(i);
      }
    }
    b_start[m] = static_cast<int>(pattern_b_rows_.size());
  }
  has_pattern_ = true;
}

bool BlockTridiagonalLdlt::increase_quality() {
  constexpr double kMaxTolerance = 1e-6;
  if (pivot_tolerance_ >= kMaxTolerance) return false;
  pivot_tolerance_ = std::min(kMaxTolerance, pivot_tolerance_ * 100.0);
  return true;
}

bool BlockTridiagonalLdlt::accumulate_inertia(int s, double threshold) {
  const int n = sizes_[s];
  const double* d = d_.data() + a_off_[s];
  const int* piv = ipiv_.data() + offsets_[s];
  bool ok = true;
  // A NaN/Inf pivot (from NaN/Inf input) counts as singular: never report an inertia for it.
  auto classify = [&](double lambda) {
    if (!(std::abs(lambda) > threshold) || !std::isfinite(lambda)) {
      ok = false;
    } else if (lambda > 0.0) {
      ++num_pos_;
    } else {
      ++num_neg_;
    }
  };
  int k = 0;
  while (k < n) {
    const double dkk = d[k + std::size_t(k) * n];
    if (piv[k] > 0) {
      classify(dkk);
      k += 1;
      continue;
    }
    // 2x2 pivot block [a b; b c], b kept in e_ (ipiv(k), ipiv(k+1) < 0). The pivoting only
    // picks it when |b| dominates, so b != 0. The det/trace sign rule would give the inertia,
    // but the singularity test needs the small eigenvalue's magnitude, so compute both
    // eigenvalues: the large one without cancellation, the small one as det / large.
    assert(k + 1 < n);
    const double a = dkk;
    const double b = e_[offsets_[s] + k];
    const double c = d[k + 1 + std::size_t(k + 1) * n];
    const double half_trace = 0.5 * (a + c);
    const double radius = std::hypot(0.5 * (a - c), b);
    const double big = half_trace >= 0.0 ? half_trace + radius : half_trace - radius;
    // Same scaling as LAPACK dsytri: avoids overflow of a*c and b*b.
    const double det = b * b * ((a / b) * (c / b) - 1.0);
    classify(big);
    classify(big != 0.0 ? det / big : 0.0);
    k += 2;
  }
  return ok;
}

void BlockTridiagonalLdlt::apply_lower_inverse(int s, double* rhs, int ld, int nrhs) const {
  const int n = sizes_[s];
  const int* piv = ipiv_.data() + offsets_[s];
  // Interchanges in formation order; |ipiv(k)| is the partner row for 1x1 and 2x2 pivots alike.
  for (int j = 0; j < nrhs; ++j) {
    double* col = rhs + std::size_t(j) * ld;
    for (int k = 0; k < n; ++k) {
      const int kp = std::abs(piv[k]) - 1;
      if (kp != k) std::swap(col[k], col[kp]);
    }
  }
  kernels::unit_lower_solve(n, nrhs, d_.data() + a_off_[s], n, rhs, ld);
}

void BlockTridiagonalLdlt::apply_lower_transpose_inverse(int s, double* rhs, int ld,
                                                         int nrhs) const {
  const int n = sizes_[s];
  const int* piv = ipiv_.data() + offsets_[s];
  kernels::unit_lower_transpose_solve(n, nrhs, d_.data() + a_off_[s], n, rhs, ld);
  for (int j = 0; j < nrhs; ++j) {
    double* col = rhs + std::size_t(j) * ld;
    for (int k = n - 1; k >= 0; --k) {
      const int kp = std::abs(piv[k]) - 1;
      if (kp != k) std::swap(col[k], col[kp]);
    }
  }
}

namespace {

// The inverse of a 2x2 pivot [d0 offdiag; offdiag d1] applied to (r0, r1), scaled by the
// off-diagonal as in LAPACK dsytrs_3, which keeps it free of overflow and of cancellation in the
// determinant. One owner of that arithmetic for both sweeps below (same operations, same order).
class ScaledPivot2x2 {
 public:
  ScaledPivot2x2(double d0, double d1, double offdiag)
      : offdiag_(offdiag), a_(d0 / offdiag), c_(d1 / offdiag), denom_(a_ * c_ - 1.0) {}
  void solve(double& x0, double& x1) const {
    const double r0 = x0 / offdiag_;
    const double r1 = x1 / offdiag_;
    x0 = (c_ * r0 - r1) / denom_;
    x1 = (a_ * r1 - r0) / denom_;
  }

 private:
  double offdiag_, a_, c_, denom_;
};

}  // namespace

void BlockTridiagonalLdlt::apply_delta_inverse(int s, double* rhs, int ld, int nrhs) const {
  const int n = sizes_[s];
  const double* d = d_.data() + a_off_[s];
  const double* e = e_.data() + offsets_[s];
  const int* piv = ipiv_.data() + offsets_[s];
  for (int k = 0; k < n;) {
    if (piv[k] > 0) {
      const double inv = 1.0 / d[k + std::size_t(k) * n];
      for (int j = 0; j < nrhs; ++j) rhs[k + std::size_t(j) * ld] *= inv;
      k += 1;
    } else {
      const ScaledPivot2x2 pivot(d[k + std::size_t(k) * n], d[k + 1 + std::size_t(k + 1) * n],
                                 e[k]);
      for (int j = 0; j < nrhs; ++j) {
        double* r = rhs + k + std::size_t(j) * ld;
        pivot.solve(r[0], r[1]);
      }
      k += 2;
    }
  }
}

// The same arithmetic as apply_delta_inverse on X = Xt^T: row k of X is column k of Xt.
ICEPLAN_KKT_VECTOR_CLONES
void BlockTridiagonalLdlt::apply_delta_inverse_transposed(int s, double* xt, int ldt) const {
  const int n = sizes_[s];
  const double* d = d_.data() + a_off_[s];
  const double* e = e_.data() + offsets_[s];
  const int* piv = ipiv_.data() + offsets_[s];
  for (int k = 0; k < n;) {
    double* x0 = xt + std::size_t(k) * ldt;
    if (piv[k] > 0) {
      const double inv = 1.0 / d[k + std::size_t(k) * n];
      for (int r = 0; r < ldt; ++r) x0[r] *= inv;
      k += 1;
    } else {
      const ScaledPivot2x2 pivot(d[k + std::size_t(k) * n], d[k + 1 + std::size_t(k + 1) * n],
                                 e[k]);
      double* x1 = x0 + ldt;
      for (int r = 0; r < ldt; ++r) pivot.solve(x0[r], x1[r]);
      k += 2;
    }
  }
}

// Default tolerance 1e-14 relative to max|K|: exact rank deficiency leaves pivots at roundoff
// level (measured <= 1e-16 relative in the tests) while Ipopt's smallest delta_c
// (1e-8 * mu^0.25 with mu >= 1e-11, i.e. ~1.8e-11) stays above it for max|K| up to ~1e3; beyond
// that, max_pivot_threshold() keeps it there.
//
// With D_s = P L Delta L^T P^T and W_s = L^{-1} P^T B_s, the Schur update is
// B_s^T D_s^{-1} B_s = W_s^T Delta^{-1} W_s = W_s^T Z_s. Forming it this way costs one
// triangular solve plus a lower-triangle-only product (about n^3 + n^3 flops for square
// blocks) instead of a full D_s^{-1} B_s solve plus a full product (2n^3 + 2n^3).
ICEPLAN_KKT_VECTOR_CLONES
bool BlockTridiagonalLdlt::factor() {
  const int S = num_stages();
  factored_ = false;
  failed_stage_ = -1;
  num_neg_ = 0;
  num_pos_ = 0;
  growth_ = 0.0;

  // The factorization reads only the lower triangles of d_, so only those are copied.
  scale_ = 0.0;
  for (int s = 0; s + 1 < S; ++s) {
    int* columns = coupled_columns_.data() + offsets_[s + 1];
    const double largest =
        has_pattern_
            ? PatternCouplingMaxAbs(coupling_block(s), sizes_[s], sizes_[s + 1],
                                    pattern_b_start_.data() + offsets_[s + 1] + s,
                                    pattern_b_rows_.data(), columns, coupled_count_[s],
                                    coupled_row_begin_[s], coupled_row_end_[s])
            : CouplingMaxAbs(coupling_block(s), sizes_[s], sizes_[s + 1], columns,
                             coupled_count_[s], coupled_row_begin_[s], coupled_row_end_[s]);
    scale_ = MaxKeepNaN(scale_, largest);
  }
  for (int s = 0; s < S; ++s) {
    int* start = packed_start_.data() + offsets_[s] + s;
    int* rows = packed_rows_.data() + packed_off_[s];
    double* values = packed_values_.data() + packed_off_[s];
    double* d = d_.data() + a_off_[s];
    const double largest =
        has_pattern_ ? PatternCopyPackLowerMaxAbs(diagonal_block(s), d, sizes_[s],
                                                  pattern_a_start_.data() + offsets_[s] + s,
                                                  pattern_a_rows_.data(), start, rows, values)
                     : CopyPackLowerMaxAbs(diagonal_block(s), d, sizes_[s], start, rows, values);
    scale_ = MaxKeepNaN(scale_, largest);
  }
  // std::min keeps a NaN product (a non-finite entry): every pivot then fails the test.
  threshold_ = std::min(pivot_tolerance_ * scale_, max_pivot_threshold_);
  const double threshold = threshold_;
  const bool wide = wide_vectors();

  for (int s = 0; s < S; ++s) {
    const int n = sizes_[s];
    if (n == 0) continue;
    double* d = d_.data() + a_off_[s];
    if (scale_ > 0.0) growth_ = std::max(growth_, MaxAbsLower(d, n) / scale_);

    // dsytrf_rk's bounded Bunch-Kaufman, operation for operation (kkt/rook_ldlt.hpp). info > 0
    // means an exact zero pivot; the factorization is still complete, so the inertia of D_s
    // can still be read (its zero pivot fails the threshold test).
    const int info = rook_ldlt_lower(n, d, n, e_.data() + offsets_[s], ipiv_.data() + offsets_[s]);
    if (!accumulate_inertia(s, threshold) || info > 0) {
      failed_stage_ = s;
      return false;
    }

    const int m = s + 1 < S ? sizes_[s + 1] : 0;
    const int c = s + 1 < S ? coupled_count_[s] : 0;
    if (c == 0) continue;
    // W_s = L_s^{-1} P_s^T B_s and Z_s = Delta_s^{-1} W_s on B_s's c nonzero columns (a zero
    // column of B_s gives a zero column of W_s and no update), formed transposed (c x n, rows
    // padded): the triangular solve and the Schur product then run along rows of length c.
    const int* columns = coupled_columns_.data() + offsets_[s + 1];
    const int cp = kernels::padded(c);
    double* wt = wt_.data();
    double* zt = zt_.data() + zt_off_[s];
    // P_s^T B_s: the interchanges in formation order, applied to the row indices.
    const int* piv = ipiv_.data() + offsets_[s];
    int* rows = row_order_.data();
    for (int k = 0; k < n; ++k) rows[k] = k;
    for (int k = 0; k < n; ++k) std::swap(rows[k], rows[std::abs(piv[k]) - 1]);
    kernels::gather_rows_transposed(n, rows, c, b_.data() + b_off_[s], n, wt, cp, columns);
    if (wide) {
      kernels::unit_lower_solve_transposed(cp, n, d, n, wt, cp, row_scratch_.data());
    } else {
      kernels::unit_lower_solve_transposed_scalar(cp, n, d, n, wt, cp);
    }
    std::copy(wt, wt + std::size_t(cp) * n, zt);
    apply_delta_inverse_transposed(s, zt, cp);
    // Rows of W_s or Z_s that are zero add nothing to the Schur update: a slack row of B_s is
    // zero, and so is its row of W_s until a pivot mixes it in (with three UAVs on F06, a
    // quarter of W_s's rows).
    int* terms = row_scratch_.data();
    int num_terms = 0;
    for (int p = 0; p < n; ++p) {
      if (!AllZero(wt + std::size_t(p) * cp, cp) && !AllZero(zt + std::size_t(p) * cp, cp)) {
        terms[num_terms++] = p;
      }
    }
    // D_{s+1} = A_{s+1} - W^T Z, lower triangle only: the stage LDL^T reads nothing else, so the
    // result is symmetric by construction.
    double* next = d_.data() + a_off_[s + 1];
    if (wide) {
      kernels::schur_lower_update_transposed(c, num_terms, wt, zt, cp, next, m, columns, terms);
    } else {
      kernels::schur_lower_update_transposed_scalar(c, num_terms, wt, zt, cp, next, m, columns,
                                                    terms);
    }
  }
  factored_ = true;
  return true;
}

// K = L D L^T with L_{s+1,s} = B_s^T D_s^{-1} and D_s^{-1} = P L_s^{-T} Delta^{-1} L_s^{-1} P^T.
// Forward:  y_s = L_s^{-1} P^T w_s and w_{s+1} = b_{s+1} - Z_s^T y_s (= B_s^T D_s^{-1} w_s).
// Backward: x_s = P L_s^{-T} (Delta^{-1} y_s - Z_s x_{s+1}) (= D_s^{-1} (w_s - B_s x_{s+1})).
// Each stage factor is split across the two sweeps, so no D_s^{-1} B_s is ever needed.
void BlockTridiagonalLdlt::solve(double* rhs, int nrhs) const {
  assert(factored_);
  if (dim_ == 0 || nrhs <= 0) return;
  const int S = num_stages();
  const int ld = dim_;
  for (int s = 0; s < S; ++s) {
    const int n = sizes_[s];
    if (n == 0) continue;
    apply_lower_inverse(s, rhs + offsets_[s], ld, nrhs);
    const int c = s + 1 < S ? coupled_count_[s] : 0;
    if (c == 0) continue;
    kernels::gemm_tn_transposed(c, nrhs, n, -1.0, zt_.data() + zt_off_[s], kernels::padded(c),
                                rhs + offsets_[s], ld, rhs + offsets_[s + 1], ld,
                                coupled_columns_.data() + offsets_[s + 1]);
  }
  for (int s = S - 1; s >= 0; --s) {
    const int n = sizes_[s];
    if (n == 0) continue;
    apply_delta_inverse(s, rhs + offsets_[s], ld, nrhs);
    if (s + 1 < S && coupled_count_[s] > 0) {
      const int c = coupled_count_[s];
      kernels::gemm_nn_transposed(n, nrhs, c, -1.0, zt_.data() + zt_off_[s], kernels::padded(c),
                                  rhs + offsets_[s + 1], ld, rhs + offsets_[s], ld,
                                  coupled_columns_.data() + offsets_[s + 1]);
    }
    apply_lower_transpose_inverse(s, rhs + offsets_[s], ld, nrhs);
  }
}

void BlockTridiagonalLdlt::multiply(const double* x, double* y, int nrhs) const {
  product(x, y, nrhs, false);
}

void BlockTridiagonalLdlt::product(const double* x, double* y, int nrhs,
                                   bool factored_pattern) const {
  if (dim_ == 0 || nrhs <= 0) return;
  if (factored_pattern) {
    product_factored_pattern(x, y, nrhs);
    return;
  }
  const int S = num_stages();
  const int ld = dim_;
  for (int s = 0; s < S; ++s) {
    const int n = sizes_[s];
    if (n == 0) continue;
    // Reads only the lower triangle of A_s, matching the fill contract.
    kernels::symm_lower(n, nrhs, diagonal_block(s), n, x + offsets_[s], ld, y + offsets_[s], ld);
    if (s + 1 < S) {
      kernels::gemm_nn(n, nrhs, sizes_[s + 1], 1.0, coupling_block(s), n, x + offsets_[s + 1], ld,
                       y + offsets_[s], ld);
    }
    if (s > 0) {
      kernels::gemm_tn(n, nrhs, sizes_[s - 1], 1.0, coupling_block(s - 1), sizes_[s - 1],
                       x + offsets_[s - 1], ld, y + offsets_[s], ld);
    }
  }
}

// The product on the nonzero entries of the A_s and the nonzero rows and columns of the B_s that
// the last factor() found: each y_ij gets the same nonzero terms in the same order as in the
// dense product.
void BlockTridiagonalLdlt::product_factored_pattern(const double* x, double* y, int nrhs) const {
  const int S = num_stages();
  const int ld = dim_;
  for (int s = 0; s < S; ++s) {
    const int n = sizes_[s];
    if (n == 0) continue;
    PackedSymmLower(n, nrhs, packed_start_.data() + offsets_[s] + s,
                    packed_rows_.data() + packed_off_[s], packed_values_.data() + packed_off_[s],
                    x + offsets_[s], ld, y + offsets_[s], ld);
    if (s + 1 < S) {
      const int* columns = coupled_columns_.data() + offsets_[s + 1];
      const int begin = coupled_row_begin_[s];
      const int rows = coupled_row_end_[s] - begin;
      for (int q = 0; q < coupled_count_[s]; ++q) {
        const int p = columns[q];
        kernels::gemm_nn(rows, nrhs, 1, 1.0, coupling_block(s) + std::size_t(p) * n + begin, n,
                         x + offsets_[s + 1] + p, ld, y + offsets_[s] + begin, ld);
      }
    }
    if (s > 0) {
      const int* columns = coupled_columns_.data() + offsets_[s];
      const int begin = coupled_row_begin_[s - 1];
      const int rows = coupled_row_end_[s - 1] - begin;
      const int previous = sizes_[s - 1];
      for (int q = 0; q < coupled_count_[s - 1]; ++q) {
        const int i = columns[q];
        kernels::gemm_tn(1, nrhs, rows, 1.0,
                         coupling_block(s - 1) + std::size_t(i) * previous + begin, previous,
                         x + offsets_[s - 1] + begin, ld, y + offsets_[s] + i, ld);
      }
    }
  }
}

double BlockTridiagonalLdlt::residual(const double* x, const double* b, double* r, int nrhs) const {
  return residual(x, b, r, nrhs, false);
}

double BlockTridiagonalLdlt::residual(const double* x, const double* b, double* r, int nrhs,
                                      bool factored_pattern) const {
  product(x, r, nrhs, factored_pattern);
  const std::size_t total = std::size_t(dim_) * std::size_t(std::max(nrhs, 0));
  for (std::size_t i = 0; i < total; ++i) r[i] = b[i] - r[i];
  return MaxAbs(r, total);
}

double BlockTridiagonalLdlt::solve_refined(const double* b, double* x, double* work, int nrhs,
                                           int max_steps, double rel_tol) const {
  const std::size_t total = std::size_t(dim_) * std::size_t(std::max(nrhs, 0));
  std::copy(b, b + total, x);
  solve(x, nrhs);
  const double b_norm = MaxAbs(b, total);
  for (int step = 0;; ++step) {
    const double r_norm = residual(x, b, work, nrhs, true);
    const double denom = scale_ * MaxAbs(x, total) + b_norm;
    // x = b = 0 gives 0 / 0: exact. A NaN numerator or denominator stays NaN (fails the test).
    const double rel = denom == 0.0 ? 0.0 : r_norm / denom;
    if (rel <= rel_tol || step >= max_steps) return rel;
    solve(work, nrhs);
    for (std::size_t i = 0; i < total; ++i) x[i] += work[i];
  }
}

}  // namespace iceplan::kkt
