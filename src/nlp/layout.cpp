#include "nlp/layout.hpp"

#include <stdexcept>

namespace iceplan {

Layout::Layout(int num_segments, int num_modelled_targets)
    : num_segments_(num_segments), num_modelled_targets_(num_modelled_targets) {
  if (num_segments <= 0) throw std::invalid_argument("Layout: num_segments must be > 0");
  if (num_modelled_targets < 0) throw std::invalid_argument("Layout: negative target count");
}

namespace {

// Nodes s and s+1's UAV states and inputs, in the places kernel K names.
template <class K>
Locals<K> segment_locals(const Layout& layout, int segment) {
  Locals<K> locals{};
  for (const UavLocal& entry : segment_uav_locals<K>()) {
    const int node = segment + entry.node;
    locals[entry.local] =
        entry.is_input ? layout.input(node, entry.index) : layout.state(node, entry.index);
  }
  return locals;
}

}  // namespace

Locals<generated::UavDefect> Layout::uav_locals(int segment) const {
  return segment_locals<generated::UavDefect>(*this, segment);
}

Locals<generated::UncertaintyDefect> Layout::target_locals(int segment, int target) const {
  using generated::UncertaintyDefect;
  Locals<UncertaintyDefect> locals = segment_locals<UncertaintyDefect>(*this, segment);
  locals[UncertaintyDefect::kLocalUncertainty0] = uncertainty(segment, target);
  locals[UncertaintyDefect::kLocalUncertainty1] = uncertainty(segment + 1, target);
  return locals;
}

}  // namespace iceplan
