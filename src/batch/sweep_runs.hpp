// A sweep's runs: the cartesian product of its axes, each run validated by the scenario loader
// and named for its folder (expand_sweep in iceplan/batch.hpp). The pieces the sweep reader
// shares: how a label reads in a folder name, how axes are named, and how a problem is
// reported where the sweep wrote it.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "iceplan/batch.hpp"
#include "iceplan/errors.hpp"

namespace iceplan {

// A label as it reads in a folder name: every character but letters, digits and _ . + -
// becomes '-'.
std::string folder_safe(std::string_view label);

// Each axis's column and folder-name label: the last step of its key path ("horizon.segments"
// -> "segments", "targets[0].north_m" -> "north_m"), or the whole path with brackets as dots
// when that is ambiguous.
void name_axes(std::vector<Axis>& axes);

// ScenarioError at `where` in `file`.
[[noreturn]] void fail_at(const std::string& file, const SweepLocation& where,
                          const std::string& message,
                          ScenarioError::Kind kind = ScenarioError::Kind::kBadValue);

}  // namespace iceplan
