// Triplet structures of the constraint Jacobian and the Lagrangian Hessian, computed once
// per Layout by a visitor of for_each_block.
#pragma once

#include <vector>

#include "nlp/kernel_params.hpp"
#include "nlp/layout.hpp"

namespace iceplan {

struct Sparsity {
  // Jacobian: constraint blocks in traversal order, each kernel's kJacRow/kJacCol order; the
  // value pass writes the kernels' jac_nz back to back.
  std::vector<int> jacobian_rows;
  std::vector<int> jacobian_cols;
  // Hessian: merged lower triangle (row >= col) of all blocks; overlapping corners of
  // consecutive segments and the objective terms share entries.
  std::vector<int> hessian_rows;
  std::vector<int> hessian_cols;
  // For every kernel Hessian entry in traversal order (constraints, then objective terms),
  // the index of the merged entry it adds into.
  std::vector<int> hessian_destination;
};

Sparsity build_sparsity(const Layout& layout, const KernelParameters& params);

}  // namespace iceplan
