// A typed reader over a YAML tree, for scenario files and sweep files alike. yaml-cpp keeps
// every scalar as text, so the YAML 1.2 core schema is resolved here (it is what tells an int
// from a float from a string: "3" vs 3). Value and Map turn the tree into typed values or a
// ScenarioError that names the file, line, column, key path and what was expected; Provenance
// says which key paths came from --set rather than from the file.
#pragma once

#include <cstdint>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <functional>
#include <limits>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "iceplan/errors.hpp"
#include "input_file.hpp"
#include "scenario/limit.hpp"
#include "spelling.hpp"
#include "text.hpp"

namespace iceplan {

// The source named in errors about a value given on the command line.
inline constexpr const char* kOverrideSource = "--set";

// "horizon" + "segments" -> "horizon.segments"; "" + "name" -> "name".
std::string join_path(const std::string& parent, std::string_view key);
// "targets" + 2 -> "targets[2]".
std::string index_path(const std::string& parent, std::size_t index);

// The 1-based line and column of a mark; 0 where yaml-cpp has none.
struct FilePosition {
  int line = 0;
  int column = 0;
};
FilePosition position_of(const YAML::Mark& mark);

// The whole text of an input file (a scenario, a sweep, the GeoJSON of targets_from);
// ScenarioError naming the file when it cannot be read. Scenario and sweep files are
// at most kMaxYamlFileBytes (input_file.hpp).
std::string read_input_file(const std::string& path);
// Target, zone and scenario names: letters, digits, '_', '.', '-' and not empty, since names end
// up in file names and CSV headers.
// Names name folders and files too (a team UAV's OUT/<name>/): "." and ".." would be others.
inline constexpr const char* kNameRule =
    "a name of letters, digits, '_', '.' and '-', not dots alone";
bool is_valid_name(std::string_view text);

// Every YAML document iceplan reads (scenario, sweep, a --set value) is bounded in nesting and
// in size with its aliases expanded, since readers walk the expanded tree: ten lines of anchors
// that each repeat the previous one ten times expand to 10^10 values.
inline constexpr int kMaxYamlDepth = 64;
inline constexpr std::size_t kMaxYamlNodes = 1'000'000;

// The tree of a YAML document; ScenarioError at the syntax error or the passed bound otherwise.
YAML::Node parse_document(const std::string& text, const std::string& origin);
// The same, leaving yaml-cpp's parse errors (YAML::ParserException) to the caller.
YAML::Node load_bounded(const std::string& text, const std::string& origin);

// ------------------------------------------------------------------------------------------
// Scalars under the core schema.

enum class ScalarKind { kNull, kBool, kInt, kFloat, kString };

struct ScalarValue {
  ScalarKind kind = ScalarKind::kString;
  long long integer = 0;
  double number = 0.0;
  bool boolean = false;
};

ScalarValue classify(const YAML::Node& node);

// ------------------------------------------------------------------------------------------
// Provenance: nodes parsed from --set text carry marks into that text, not into the file, so
// which key paths came from overrides is tracked explicitly.

class Provenance {
 public:
  explicit Provenance(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }

  void add_override(std::string path) { overridden_.insert(std::move(path)); }

  // True when the path or any of its ancestors was set by an override.
  bool from_override(std::string_view path) const;

  [[noreturn]] void fail(const std::string& path, const YAML::Mark& mark,
                         const std::string& message,
                         ScenarioError::Kind kind = ScenarioError::Kind::kBadValue) const;

 private:
  std::string file_;
  std::set<std::string, std::less<>> overridden_;
};

class Map;

// The node at one key path, or the absence of one (then problems are reported at the parent).
class Value {
 public:
  // `key_mark`: where the key naming this value was written (a list item's or a missing
  // key's: its parent's), which is also where a null value is reported.
  Value(const Provenance& provenance, YAML::Node node, std::string path, YAML::Mark key_mark);

  static Value missing(const Provenance& provenance, std::string path, YAML::Mark parent_mark);

  bool present() const { return present_; }
  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }
  const YAML::Mark& mark() const { return mark_; }
  const YAML::Mark& key_mark() const { return key_mark_; }
  const Provenance& provenance() const { return *provenance_; }

  [[noreturn]] void fail(const std::string& message) const;
  // The same, reported where the key was written (a problem with the key path itself).
  [[noreturn]] void fail_at_key(const std::string& message) const;
  [[noreturn]] void fail_expected(const std::string& what) const;

  // How the value reads in a message: 'abc', -3, a map, an empty list, nothing.
  std::string got() const;

  double number(const Limit& limit = kAnyNumber) const;
  double number_or(double fallback, const Limit& limit = kAnyNumber) const {
    return present_ ? number(limit) : fallback;
  }

  int integer(const Limit& limit) const;
  int integer_or(int fallback, const Limit& limit) const {
    return present_ ? integer(limit) : fallback;
  }

  bool boolean_or(bool fallback) const;

  // Any non-empty scalar, as written.
  std::string text(const std::string& what) const;
  std::string text_or(const std::string& fallback, const std::string& what) const {
    return present_ ? text(what) : fallback;
  }

  // Letters, digits, '_', '.', '-': names end up in file names and CSV headers.
  std::string name(bool allow_empty = false) const;

  // One of the spellings of an enum table (spelling.hpp), with a hint for a misspelt one.
  template <typename Table>
  auto choice(const Table& table) const {
    const std::vector<std::string_view> allowed = spellings(table);
    const std::string what = "one of " + join(allowed, ", ");
    if (!present_ || !node_.IsScalar()) fail_expected(what);
    if (const auto value = value_of(table, node_.Scalar())) return *value;
    std::string message = "expected " + what + ", got " + got();
    if (const auto near = closest_spelling(node_.Scalar(), allowed)) {
      message += "; did you mean " + quote(*near) + "?";
    }
    fail(message);
  }

  template <typename Table, typename E>
  E choice_or(E fallback, const Table& table) const {
    return present_ ? choice(table) : fallback;
  }

  // Absent or null reads as an empty list.
  std::vector<Value> list(const std::string& what) const;

  // Absent or null reads as an empty map; the allowed keys are checked at once.
  Map map(std::span<const std::string_view> allowed) const;
  // The same for a section that must be given.
  Map required_map(std::span<const std::string_view> allowed) const;
  // A map with free keys (solver.ipopt, a sweep's axes).
  Map free_map(const std::string& what) const;

 private:
  const Provenance* provenance_;
  YAML::Node node_;
  std::string path_;
  YAML::Mark mark_;
  YAML::Mark key_mark_;
  bool present_;
};

// A map whose keys have been checked: all allowed, none twice.
class Map {
 public:
  Map(const Value& self, std::span<const std::string_view> allowed, bool any_key,
      const std::string& what);

  const Value& self() const { return self_; }

  bool has(std::string_view key) const { return find(key) != nullptr; }

  // Reading a key the section does not declare is a bug in the schema, not in the file.
  Value operator[](std::string_view key) const;

  const std::vector<std::pair<std::string, Value>>& entries() const { return entries_; }

 private:
  bool allows(std::string_view key) const;
  const Value* find(std::string_view key) const;

  Value self_;
  std::vector<std::string_view> allowed_;
  bool any_key_;
  std::vector<std::pair<std::string, Value>> entries_;
};

}  // namespace iceplan
