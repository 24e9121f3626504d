#include "nlp/memory_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "iceplan/errors.hpp"
#include "nlp/layout.hpp"
#include "nlp/target_windows.hpp"
#include "text.hpp"

namespace iceplan {
namespace {

std::string whole(double count) { return std::to_string(static_cast<long long>(count)); }

// With windows (solver.target_windows, after the first pass) a node holds only the targets whose
// window covers it: the stage blocks are those of its own count, not of every target. Counted
// from the windows' ends, so that the estimate stays O(S + K).
MemoryEstimate windowed_estimate(const Scenario& scenario) {
  const std::vector<NodeWindow> windows = node_windows(scenario);
  const int nodes = scenario.horizon.segments + 1;
  // held[j]: targets on node j; on_segment[s]: targets on both of segment s's nodes.
  std::vector<int> node_change(static_cast<std::size_t>(nodes) + 1, 0);
  std::vector<int> segment_change(static_cast<std::size_t>(nodes) + 1, 0);
  for (const NodeWindow& w : windows) {
    if (w.empty()) continue;
    ++node_change[static_cast<std::size_t>(w.first)];
    --node_change[static_cast<std::size_t>(w.last) + 1];
    ++segment_change[static_cast<std::size_t>(w.first)];
    --segment_change[static_cast<std::size_t>(w.last)];
  }
  const double uavs = scenario.num_uavs();
  const double path_rows =
      uavs * (2.0 * static_cast<double>(scenario.zones.size()) + (scenario.recovery ? 1.0 : 0.0)) +
      uavs * (uavs - 1.0) * (scenario.separation_m > 0.0 ? 1.0 : 0.0);
  MemoryEstimate estimate;
  double block_entries = 0.0;
  int held = 0, on_segment = 0;
  for (int j = 0; j < nodes; ++j) {
    held += node_change[static_cast<std::size_t>(j)];
    const double node_size = uavs * (Layout::kNumUavStates + Layout::kNumInputs) + held;
    estimate.variables += node_size;
    double rows = node_size;
    if (j > 0) {  // the stage of node j holds the rows of the segment that ends at it
      const double segment_rows = uavs * Layout::kNumUavStates + on_segment;
      estimate.constraints += segment_rows + path_rows;
      rows += segment_rows + path_rows;
    }
    on_segment += segment_change[static_cast<std::size_t>(j)];
    estimate.stage_rows = std::max(estimate.stage_rows, rows);
    block_entries += rows * rows;
  }
  estimate.bytes = kBytesPerRow * (estimate.variables + estimate.constraints) +
                   kStageBlockCopies * block_entries * static_cast<double>(sizeof(double));
  return estimate;
}

}  // namespace

MemoryEstimate estimate_memory(const Scenario& scenario) {
  if (!scenario.uncertainty_windows_s.empty()) return windowed_estimate(scenario);
  const Layout::Size size =
      Layout::size_of(scenario.horizon.segments, scenario.num_modelled_targets(),
                      static_cast<double>(scenario.zones.size()), scenario.recovery.has_value(),
                      scenario.num_uavs());
  MemoryEstimate estimate;
  estimate.variables = size.variables;
  estimate.constraints = size.constraints;
  estimate.stage_rows = size.stage_rows;
  estimate.bytes = kBytesPerRow * (size.variables + size.constraints) +
                   kStageBlockCopies * size.stages * size.stage_rows * size.stage_rows *
                       static_cast<double>(sizeof(double));
  return estimate;
}

namespace {
constexpr double kMiB = 1024.0 * 1024.0;
}  // namespace

bool memory_within_limit(const Scenario& scenario) {
  return estimate_memory(scenario).bytes <=
         static_cast<double>(scenario.solver.max_memory_mb) * kMiB;
}

void require_memory_within_limit(const Scenario& scenario) {
  if (memory_within_limit(scenario)) return;
  const MemoryEstimate estimate = estimate_memory(scenario);
  const std::string origin = scenario.source_path.empty() ? "<scenario>" : scenario.source_path;
  throw ScenarioError(
      origin, 0, 0, "solver.max_memory_mb",
      "an NLP within " + std::to_string(scenario.solver.max_memory_mb) + " MiB, got an estimated " +
          whole(std::ceil(estimate.bytes / kMiB)) +
          " MiB for horizon.segments = " + std::to_string(scenario.horizon.segments) + " and " +
          count_of(scenario.targets.size(), "target") + " (" + whole(estimate.variables) +
          " variables, " + whole(estimate.constraints) + " constraints, KKT stage blocks of " +
          whole(estimate.stage_rows) +
          " rows); use fewer segments or targets, or raise solver.max_memory_mb if the "
          "machine has the memory");
}

}  // namespace iceplan
