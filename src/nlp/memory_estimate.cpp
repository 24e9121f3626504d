#include "nlp/memory_estimate.hpp"

#include <cmath>
#include <string>

#include "iceplan/errors.hpp"
#include "nlp/layout.hpp"
#include "text.hpp"

namespace iceplan {
namespace {

std::string whole(double count) { return std::to_string(static_cast<long long>(count)); }

}  // namespace

MemoryEstimate estimate_memory(const Scenario& scenario) {
  const Layout::Size size =
      Layout::size_of(scenario.horizon.segments, scenario.num_modelled_targets(),
                      static_cast<double>(scenario.zones.size()), scenario.recovery.has_value());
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
