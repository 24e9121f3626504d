#include "nlp/sparsity.hpp"

#include <algorithm>
#include <unordered_map>

#include "nlp/blocks.hpp"

namespace iceplan {
namespace {

class SparsityVisitor {
 public:
  explicit SparsityVisitor(Sparsity& out) : out_(out) {}

  template <Kernel K>
  void constraint(const Locals<K>& locals, const double*, int first_row) {
    for (int k = 0; k < K::kJacNnz; ++k) {
      out_.jacobian_rows.push_back(first_row + K::kJacRow[k]);
      out_.jacobian_cols.push_back(locals[K::kJacCol[k]]);
    }
    add_hessian<K>(locals);
  }

  template <Kernel K>
  void objective(const Locals<K>& locals, const double*) {
    add_hessian<K>(locals);
  }

 private:
  template <Kernel K>
  void add_hessian(const Locals<K>& locals) {
    for (int k = 0; k < K::kHessNnz; ++k) {
      // Local lower triangle need not map to global lower triangle: sort the pair.
      const int a = locals[K::kHessRow[k]], b = locals[K::kHessCol[k]];
      const int row = std::max(a, b), col = std::min(a, b);
      const long long key = static_cast<long long>(row) * (1LL << 32) + col;
      auto [it, inserted] = index_.try_emplace(key, static_cast<int>(out_.hessian_rows.size()));
      if (inserted) {
        out_.hessian_rows.push_back(row);
        out_.hessian_cols.push_back(col);
      }
      out_.hessian_destination.push_back(it->second);
    }
  }

  Sparsity& out_;
  std::unordered_map<long long, int> index_;
};

}  // namespace

Sparsity build_sparsity(const Layout& layout, const KernelParameters& params) {
  Sparsity sparsity;
  SparsityVisitor visitor(sparsity);
  for_each_block(layout, params, visitor);
  return sparsity;
}

}  // namespace iceplan
