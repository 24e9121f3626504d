// The multi-start's choice of the start to keep (src/batch/multi_start.cpp), which
// run_multi_start (iceplan/batch.hpp) makes.
#pragma once

#include <vector>

#include "iceplan/summary.hpp"

namespace iceplan {

// The start to keep: the lowest objective among those that passed, the lowest index of equal
// ones (the same file gives the same plan); when none passed, the lowest index that reported a
// status (start 0 unless it crashed), as a single failed solve would; -1 when none did.
int choose_start(const std::vector<StartOutcome>& starts);

}  // namespace iceplan
