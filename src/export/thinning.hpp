// Thinning a plan's nodes for export (src/export/thinning.cpp): thin_nodes, which
// make_geo_mission applies, and its two rules, apart so that their bounds are tested on paths of
// any shape, not only on a plan directory's.
#pragma once

#include <cstddef>
#include <vector>

#include "iceplan/export.hpp"
#include "iceplan/geo.hpp"

namespace iceplan {

// The kept nodes' indices, ascending, always with the first and the last: every Nth, or
// Douglas-Peucker within the tolerance (validate_thinning's, iceplan/export.hpp).
std::vector<std::size_t> thin_nodes(const ExportPlan& plan, const Thinning& thinning);

// Indices of the kept nodes, ascending, always with the first and the last.
std::vector<std::size_t> thin_every(std::size_t num_nodes, int every);

// Douglas-Peucker on the north/east plane: every dropped node lies within tolerance_m of the
// kept polyline, and so (the dropped stretch being a connected curve between two kept nodes)
// every point of either polyline lies within tolerance_m of the other.
std::vector<std::size_t> thin_to_tolerance(const std::vector<LocalPoint>& path, double tolerance_m);

}  // namespace iceplan
