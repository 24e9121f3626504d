// An enum's spellings in files, tables and on the command line: one table per enum serves both
// directions, so that whatever iceplan writes reads back as the same value.
#pragma once

#include <iterator>
#include <optional>
#include <string_view>
#include <vector>

namespace iceplan {

template <typename E>
struct Spelling {
  const char* text;
  E value;
};

// "unknown" for a value the table lacks (every table lists all of its enum's values).
template <typename Table, typename E>
const char* spelling_of(const Table& table, E value) {
  for (const auto& spelling : table) {
    if (spelling.value == value) return spelling.text;
  }
  return "unknown";
}

template <typename Table>
auto value_of(const Table& table, std::string_view text)
    -> std::optional<decltype(std::begin(table)->value)> {
  for (const auto& spelling : table) {
    if (text == spelling.text) return spelling.value;
  }
  return std::nullopt;
}

// Every spelling in table order, for messages and spelling hints.
template <typename Table>
std::vector<std::string_view> spellings(const Table& table) {
  std::vector<std::string_view> out;
  for (const auto& spelling : table) out.emplace_back(spelling.text);
  return out;
}

}  // namespace iceplan
