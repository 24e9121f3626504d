// GENERATED FILE - DO NOT EDIT. From codegen/model.py by codegen/generate.py.
// Regenerate: cmake --build build --target codegen    Verify: ctest -R codegen_up_to_date
#pragma once

#include "nlp/generated/uav_defect.hpp"
#include "nlp/generated/uncertainty_defect.hpp"
#include "nlp/generated/team_uncertainty_defect.hpp"
#include "nlp/generated/zone_terms.hpp"
#include "nlp/generated/separation_terms.hpp"
#include "nlp/generated/objective_terms.hpp"

namespace iceplan::generated {

// Kernel types to iterate over at compile time (fold expressions, typed tests).
template <class... Kernels>
struct KernelList {};

// Every kernel of codegen/model.py.
using AllKernels = KernelList<UavDefect, UncertaintyDefect, UncertaintyDefect2Uavs, UncertaintyDefect3Uavs, ZoneAtNode, ZoneAtMidpoint, SeparationAtNode, SeparationAtMidpoint, QuadraticDistance, NormDistance, ExponentialDistance, UncertaintyLevel, InputEffort>;
// Kernels whose rows are constraints g = 0 of one segment.
using DefectKernels = KernelList<UavDefect, UncertaintyDefect, UncertaintyDefect2Uavs, UncertaintyDefect3Uavs>;
// Kernels whose rows are inequality constraints at one node or segment midpoint.
using PathKernels = KernelList<ZoneAtNode, ZoneAtMidpoint, SeparationAtNode, SeparationAtMidpoint>;
// Kernels of one row: a term summed into the objective.
using ObjectiveKernels = KernelList<QuadraticDistance, NormDistance, ExponentialDistance, UncertaintyLevel, InputEffort>;

}  // namespace iceplan::generated
