// Checks for options that must be positive, with messages that say what is expected. CLI11's
// PositiveNumber answers `--jobs 0` with "Value 0 not in range 0.000000 to 1797...", a range
// that seems to contain the rejected value.
#pragma once

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <optional>
#include <string>

#include "text.hpp"

namespace iceplan::cli {

// A whole number >= 1; `expected` says of what ("runs at a time").
inline CLI::Validator positive_count(const std::string& expected) {
  return CLI::Validator(
      [expected](std::string& text) -> std::string {
        long value = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (ec == std::errc() && end == text.data() + text.size() && value >= 1) return {};
        return "expected a whole number >= 1 (" + expected + "), got '" + text + "'";
      },
      "INT >= 1");
}

// A finite number > 0; `expected` says of what ("a radius in metres").
inline CLI::Validator positive_number(const std::string& expected) {
  return CLI::Validator(
      [expected](std::string& text) -> std::string {
        const std::optional<double> value = parse_number(text);
        if (value && std::isfinite(*value) && *value > 0.0) return {};
        return "expected " + expected + " > 0, got '" + text + "'";
      },
      "NUMBER > 0");
}

}  // namespace iceplan::cli
