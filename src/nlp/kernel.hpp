// The contract every generated kernel (src/nlp/generated/*.hpp) meets, its kind as the
// generator lists it (kernel_list.hpp), and the one place that moves values between the global
// vectors and a kernel's local tuple.
#pragma once

#include <array>
#include <concepts>
#include <type_traits>

#include "iceplan/dynamics.hpp"
#include "nlp/generated/kernel_list.hpp"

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

template <class K, class List>
inline constexpr bool kListed = false;
template <class K, class... Listed>
inline constexpr bool kListed<K, generated::KernelList<Listed...>> = (std::is_same_v<K, Listed> ||
                                                                      ...);

// Rows that are constraints g = 0 of one segment.
template <class K>
concept DefectKernel = Kernel<K> && kListed<K, generated::DefectKernels>;

// Rows that are inequality constraints at one node or one segment's collocation point.
template <class K>
concept PathKernel = Kernel<K> && kListed<K, generated::PathKernels>;

// Rows of g: equalities (defects) or inequalities (path rows).
template <class K>
concept ConstraintKernel = DefectKernel<K> || PathKernel<K>;

// One row: a term added to the objective.
template <class K>
concept ObjectiveKernel = Kernel<K> && kListed<K, generated::ObjectiveKernels> && K::kNumRows == 1;

template <Kernel K>
using Locals = std::array<int, K::kNumVars>;

// One UAV entry of a segment kernel's local tuple: which node of the segment (0: s, 1: s+1),
// whether a state or an input, and its index in the model's order (iceplan/dynamics.hpp).
struct UavLocal {
  int local;
  int node;
  bool is_input;
  int index;
};

// The correspondence between a segment kernel's names and the model's order, the one place
// it is written: the NLP's layout and the initial guess both place values through it.
template <class K>
constexpr std::array<UavLocal, 2 * (state::kNumUav + input::kCount)> segment_uav_locals() {
  return {{{K::kLocalNorth0, 0, false, state::kNorth},
           {K::kLocalEast0, 0, false, state::kEast},
           {K::kLocalSpeed0, 0, false, state::kSpeed},
           {K::kLocalHeading0, 0, false, state::kHeading},
           {K::kLocalAccel0, 0, true, input::kAccel},
           {K::kLocalBank0, 0, true, input::kBank},
           {K::kLocalNorth1, 1, false, state::kNorth},
           {K::kLocalEast1, 1, false, state::kEast},
           {K::kLocalSpeed1, 1, false, state::kSpeed},
           {K::kLocalHeading1, 1, false, state::kHeading},
           {K::kLocalAccel1, 1, true, input::kAccel},
           {K::kLocalBank1, 1, true, input::kBank}}};
}

// The kernel's local tuple, read from the global decision vector.
template <Kernel K>
std::array<double, K::kNumVars> gather(const Locals<K>& locals, const double* z) {
  std::array<double, K::kNumVars> local{};
  for (int i = 0; i < K::kNumVars; ++i) local[i] = z[locals[i]];
  return local;
}

// The uncertainty defect kernel of a team of num_uavs UAVs: UncertaintyDefect for one,
// UncertaintyDefect2Uavs and UncertaintyDefect3Uavs for more (codegen/model.py). The one place
// that maps a team size to its kernel: f is called with KernelOf<that kernel>.
template <class K>
struct KernelOf {
  using type = K;
};
template <class F>
void with_uncertainty_kernel(int num_uavs, F&& f) {
  switch (num_uavs) {
    case 1:
      f(KernelOf<generated::UncertaintyDefect>{});
      break;
    case 2:
      f(KernelOf<generated::UncertaintyDefect2Uavs>{});
      break;
    default:
      f(KernelOf<generated::UncertaintyDefect3Uavs>{});
      break;
  }
}

}  // namespace iceplan
