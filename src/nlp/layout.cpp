#include "nlp/layout.hpp"

#include <stdexcept>

namespace iceplan {

Layout::Layout(int num_segments, int num_modelled_targets)
    : num_segments_(num_segments), num_modelled_targets_(num_modelled_targets) {
  if (num_segments <= 0) throw std::invalid_argument("Layout: num_segments must be > 0");
  if (num_modelled_targets < 0) throw std::invalid_argument("Layout: negative target count");
}

std::array<int, Layout::kUavLocals> Layout::uav_locals(int segment) const {
  std::array<int, kUavLocals> locals{};
  for (int node = 0; node < 2; ++node) {
    const int base = node * (kNumUavStates + kNumInputs);
    for (int i = 0; i < kNumUavStates; ++i) locals[base + i] = state(segment + node, i);
    for (int i = 0; i < kNumInputs; ++i)
      locals[base + kNumUavStates + i] = input(segment + node, i);
  }
  return locals;
}

std::array<int, Layout::kTargetLocals> Layout::target_locals(int segment, int target) const {
  std::array<int, kTargetLocals> locals{};
  const auto uav = uav_locals(segment);
  for (int i = 0; i < kUavLocals; ++i) locals[i] = uav[i];
  locals[kUavLocals] = uncertainty(segment, target);
  locals[kUavLocals + 1] = uncertainty(segment + 1, target);
  return locals;
}

}  // namespace iceplan
