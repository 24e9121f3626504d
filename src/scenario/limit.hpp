// Limits on numbers, which also describe themselves for error messages: the loader's reader
// (yaml_reader.hpp) and the scenario's ranges (validate.hpp) state theirs with them.
#pragma once

#include <limits>
#include <string>

#include "text.hpp"

namespace iceplan {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

struct Limit {
  double lower = -kInf;
  double upper = kInf;
  bool lower_open = false;
  bool upper_open = false;

  constexpr bool contains(double value) const {
    const bool above = lower_open ? value > lower : value >= lower;
    const bool below = upper_open ? value < upper : value <= upper;
    return above && below;
  }

  // " > 0", " >= 0", " in [-90, 90]", or "" when any finite number will do.
  std::string describe() const {
    const bool has_lower = lower > -kInf;
    const bool has_upper = upper < kInf;
    if (has_lower && has_upper) {
      return std::string(" in ") + (lower_open ? "(" : "[") + format_number(lower) + ", " +
             format_number(upper) + (upper_open ? ")" : "]");
    }
    if (has_lower) return (lower_open ? " > " : " >= ") + format_number(lower);
    if (has_upper) return (upper_open ? " < " : " <= ") + format_number(upper);
    return "";
  }
};

inline constexpr Limit kAnyNumber{};
inline constexpr Limit kPositive{0.0, kInf, true, false};
inline constexpr Limit kNonNegative{0.0, kInf, false, false};
constexpr Limit closed(double lower, double upper) { return {lower, upper, false, false}; }
constexpr Limit open(double lower, double upper) { return {lower, upper, true, true}; }
// (0, upper]: a quantity that must be positive and has a largest sensible value.
constexpr Limit positive_up_to(double upper) { return {0.0, upper, true, false}; }

}  // namespace iceplan
