// Text helpers shared by every stage: numbers as text (format_number and parse_number are
// inverses), quoting and listing words in messages, and the spelling hint for a misspelt word.
#pragma once

#include <cctype>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace iceplan {

// Shortest text that reads back as the same double ("0.1", "1e-08", "nan", "-inf").
std::string format_number(double value);

// The inverse: the whole of `text` as a double (a leading '+' allowed, no white space), or
// nullopt. Callers trim what their format allows around a number.
std::optional<double> parse_number(std::string_view text);

// `text` without the spaces and tabs around it.
std::string_view trim(std::string_view text);

inline bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// "1 element", "3 elements".
inline std::string count_of(std::size_t count, const std::string& noun) {
  if (count == 1) return "1 " + noun;
  return std::to_string(count) + " " + noun + (!noun.empty() && noun.back() == 's' ? "es" : "s");
}

// 'text', for a word in a message.
std::string quote(std::string_view text);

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

// The allowed spelling a misspelt word most likely meant: the same word in another case, or
// else the nearest within two edits; nullopt when none is that close.
std::optional<std::string_view> closest_spelling(std::string_view word,
                                                 std::span<const std::string_view> allowed);

}  // namespace iceplan
