// Small text helpers for error messages, shared by the scenario loader and the sweep reader so
// that both quote and list things the same way.
#pragma once

#include <string>
#include <string_view>

namespace iceplan {

inline std::string quote(std::string_view text) { return "'" + std::string(text) + "'"; }

// The words with `separator` between them ("a, b, c").
template <typename Range>
std::string join(const Range& words, std::string_view separator) {
  std::string out;
  for (const auto& word : words) {
    if (!out.empty()) out += separator;
    out += word;
  }
  return out;
}

}  // namespace iceplan
