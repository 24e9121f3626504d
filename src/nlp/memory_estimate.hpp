// How much memory the NLP of a scenario will take, estimated from its sizes before anything is
// allocated, so that a scenario too large for the machine is refused with a message instead
// of running the machine out of memory (or for hours).
#pragma once

#include "iceplan/scenario.hpp"

namespace iceplan {

// Fitted to peak resident sizes measured on `iceplan solve` (docs/outputs.md, "Limits"): per
// row of z and g, Ipopt's iterate vectors, the Jacobian and Hessian triplets, the re-simulation
// and the outputs; per KKT stage, the dense blocks of the structured solver (its diagonal block,
// the factor, the coupling to the next stage and the Schur product), which MUMPS's factor of the
// same matrix does not exceed.
inline constexpr double kBytesPerRow = 2048.0;
inline constexpr double kStageBlockCopies = 4.0;

struct MemoryEstimate {
  double variables = 0;
  double constraints = 0;
  double stage_rows = 0;
  double bytes = 0;
};

MemoryEstimate estimate_memory(const Scenario& scenario);

bool memory_within_limit(const Scenario& scenario);

// ScenarioError naming solver.max_memory_mb, the estimate and what makes it large, when the
// estimate exceeds the scenario's limit.
void require_memory_within_limit(const Scenario& scenario);

}  // namespace iceplan
