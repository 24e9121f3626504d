// Distances and flight times as the summaries print them: `decimals` after the point while the
// number is of a size a flight has, in exponent form beyond (a solve that diverged leaves
// positions near Ipopt's 1e20 limit, which fixed notation prints as a row of 21 digits).
#pragma once

#include <fmt/format.h>

#include <cmath>
#include <string>

namespace iceplan::cli {

// 1e9 m is beyond any distance within the survey extent (validate.hpp's kPosition_m), with
// speeds and horizons in their ranges.
inline constexpr double kMaxFixed = 1e9;

inline std::string fixed(double value, int decimals) {
  if (std::abs(value) < kMaxFixed) return fmt::format("{:.{}f}", value, decimals);
  return fmt::format("{:.3e}", value);  // also nan and inf
}

}  // namespace iceplan::cli
