// The contract every generated kernel (src/generated/*.hpp) meets, and the one place that
// moves values between the global vectors and a kernel's local tuple.
#pragma once

#include <array>
#include <concepts>

namespace iceplan {

template <class K>
concept Kernel = requires(const double* z, const double* p, const double* lambda, double* out) {
  { K::kNumVars } -> std::convertible_to<int>;
  { K::kNumParams } -> std::convertible_to<int>;
  { K::kNumRows } -> std::convertible_to<int>;
  { K::kJacNnz } -> std::convertible_to<int>;
  { K::kHessNnz } -> std::convertible_to<int>;
  K::kJacRow;
  K::kJacCol;
  K::kHessRow;  // lower triangle of the local tuple: kHessRow[k] >= kHessCol[k]
  K::kHessCol;
  K::eval(z, p, out);
  K::eval_jac(z, p, out);
  K::eval_hess(z, p, lambda, out);
};

template <Kernel K>
using Locals = std::array<int, K::kNumVars>;

// The kernel's local tuple, read from the global decision vector.
template <Kernel K>
std::array<double, K::kNumVars> gather(const Locals<K>& locals, const double* z) {
  std::array<double, K::kNumVars> local{};
  for (int i = 0; i < K::kNumVars; ++i) local[i] = z[locals[i]];
  return local;
}

}  // namespace iceplan
